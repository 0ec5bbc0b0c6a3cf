// The `xpbd` plugin: extended position-based dynamics with small steps.

#include "Xpbd.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::xpbd::Xpbd>(
        "xpbd", "Extended position-based dynamics with small steps: the cloth's springs as "
                "compliant distance constraints, in place of the springs force (which it does "
                "not apply; its scales still count), stable and stiff at 60 Hz.");
}

}  // namespace

WEFT_PLUGIN("xpbd", "1.0.0", "XPBD integrator with substeps (Macklin et al. 2016, 2019)",
            registerComponents)
