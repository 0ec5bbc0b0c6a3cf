#include "Gravity.h"

#include <weft/PluginApi.h>

namespace {

void registerGravity(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::gravity::Gravity>("gravity",
                                          "Uniform gravitational acceleration, a = f / m + g.");
}

}  // namespace

WEFT_PLUGIN("gravity", "1.0.0", "Gravity as the seed applies it", registerGravity)
