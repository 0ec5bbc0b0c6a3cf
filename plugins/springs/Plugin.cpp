#include "SpringForce.h"

#include <weft/PluginApi.h>

namespace {

void registerSprings(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::springs::SpringForce>(
        "springs",
        "Damped Hooke springs of the cloth, with each spring's own k, c and rest length.");
}

}  // namespace

WEFT_PLUGIN("springs", "1.0.0", "The seed's damped mass-spring force", registerSprings)
