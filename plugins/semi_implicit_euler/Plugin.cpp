#include "SemiImplicitEuler.h"

#include <weft/PluginApi.h>

namespace {

void registerSemiImplicitEuler(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::semi_implicit_euler::SemiImplicitEuler>(
        "semi_implicit_euler",
        "Semi-implicit (symplectic) Euler with the seed's viscosity factor or a damping rate.");
}

}  // namespace

WEFT_PLUGIN("semi_implicit_euler", "1.0.0", "The seed's semi-implicit Euler integrator",
            registerSemiImplicitEuler)
