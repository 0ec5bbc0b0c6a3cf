// The `sphere` plugin: the seed's sphere, and a sphere with contact and friction.

#include "SphereCollider.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::sphere::SphereCollider>("sphere",
                                                "A solid sphere: the seed's response, or a "
                                                "contact with restitution and friction.");
}

}  // namespace

WEFT_PLUGIN("sphere", "1.0.0", "Sphere collider (the seed's sphere)", registerComponents)
