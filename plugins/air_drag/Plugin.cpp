#include "AirDrag.h"

#include <weft/PluginApi.h>

namespace {

void registerAirDrag(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::air_drag::AirDrag>("air_drag",
                                           "Linear drag on each free particle, f = -c v.");
}

}  // namespace

WEFT_PLUGIN("air_drag", "1.0.0", "Linear air drag on particle velocities", registerAirDrag)
