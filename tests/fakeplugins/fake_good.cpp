#include "FakeComponents.h"

#include <weft/PluginApi.h>

static void registerFake(weft::ComponentRegistrar& registrar) {
    registrar.add<fake::ConstantForce>("fake_force", "Adds a constant force to every particle.");
    registrar.add<fake::Floor>("fake_floor", "Keeps particles above a height.");
}

WEFT_PLUGIN("fake_good", "1.0.0", "A well-formed plugin for the registry tests", registerFake)
