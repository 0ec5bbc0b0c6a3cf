// The `plane` plugin: the seed's ground, and a plane with contact and friction.

#include "PlaneCollider.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::plane::PlaneCollider>("plane", "An infinite plane: the seed's ground, or a "
                                                       "contact with restitution and friction.");
}

}  // namespace

WEFT_PLUGIN("plane", "1.0.0", "Plane collider (the seed's ground at y = -10)", registerComponents)
