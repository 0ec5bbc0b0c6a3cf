#include "ExplicitEuler.h"

#include <weft/PluginApi.h>

namespace {

void registerExplicitEuler(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::explicit_euler::ExplicitEuler>(
        "explicit_euler",
        "Forward Euler, the seed's first integrator (unstable for stiff springs).");
}

}  // namespace

WEFT_PLUGIN("explicit_euler", "1.0.0", "The seed's explicit Euler integrator",
            registerExplicitEuler)
