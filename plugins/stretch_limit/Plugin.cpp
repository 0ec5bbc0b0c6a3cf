// The `stretch_limit` plugin: Provot's deformation constraint.

#include "StretchLimit.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::stretch_limit::StretchLimit>("stretch_limit",
                                                     "Shortens springs stretched past a maximum "
                                                     "strain after every substep (Provot 1995).");
}

}  // namespace

WEFT_PLUGIN("stretch_limit", "1.0.0", "Provot's stretch limit for mass-spring cloth",
            registerComponents)
