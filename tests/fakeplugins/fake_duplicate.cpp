#include "FakeComponents.h"

#include <weft/PluginApi.h>

// Declares fake_force again, which fake_good already provides.
static void registerFake(weft::ComponentRegistrar& registrar) {
    registrar.add<fake::Floor>("fake_other_floor",
                               "Registered only if the whole plugin is accepted.");
    registrar.add<fake::ConstantForce>("fake_force", "A clash with fake_good.");
}

WEFT_PLUGIN("fake_duplicate", "1.0.0", "Declares a type that another plugin has", registerFake)
