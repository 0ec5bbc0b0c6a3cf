// The `plane` plugin: a plane with contact and friction, and the report's ground.

#include "PlaneCollider.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::plane::PlaneCollider>(
        "plane", "An infinite plane: a contact with "
                 "thickness, restitution and friction, or the report's ground.");
}

}  // namespace

WEFT_PLUGIN("plane", "1.0.0", "Plane collider (contact, or the report's ground at y = -10)",
            registerComponents)
