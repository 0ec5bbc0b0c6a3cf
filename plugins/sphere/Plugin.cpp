// The `sphere` plugin: a sphere with contact and friction, and the report's sphere.

#include "SphereCollider.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::sphere::SphereCollider>("sphere",
                                                "A solid sphere: a contact with thickness, "
                                                "restitution and friction, or the report's rule.");
}

}  // namespace

WEFT_PLUGIN("sphere", "1.0.0", "Sphere collider (contact, or the report's sphere)",
            registerComponents)
