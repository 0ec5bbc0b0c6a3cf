// The `implicit_euler` plugin: linearised backward Euler (Baraff and Witkin 1998).

#include "ImplicitEuler.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::implicit_euler::ImplicitEuler>(
        "implicit_euler", "Linearised backward Euler solved by filtered conjugate gradients: "
                          "stable with stiff springs at large steps.");
}

}  // namespace

WEFT_PLUGIN("implicit_euler", "1.0.0", "Implicit Euler integrator (Baraff and Witkin 1998)",
            registerComponents)
