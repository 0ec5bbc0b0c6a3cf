// The `self_collision` plugin: keeps a cloth from passing through itself.

#include "SelfCollider.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::self_collision::SelfCollider>(
        "self_collision",
        "Keeps parts of the cloth that are not neighbours apart: repulsion within a thickness, "
        "continuous collision detection and a fail-safe, so that the cloth never passes "
        "through itself.");
}

}  // namespace

WEFT_PLUGIN("self_collision", "1.0.0", "Cloth self-collision (Bridson et al. 2002)",
            registerComponents)
