#include "Aerodynamics.h"

#include <weft/PluginApi.h>

namespace {

void registerAerodynamics(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::aerodynamics::Aerodynamics>(
        "aerodynamics",
        "Two-sided drag and lift on each triangle against a wind velocity field with gusts and "
        "curl-noise turbulence.");
}

}  // namespace

WEFT_PLUGIN("aerodynamics", "1.0.0",
            "Air on the cloth's faces: drag, lift, gusts and divergence-free turbulence",
            registerAerodynamics)
