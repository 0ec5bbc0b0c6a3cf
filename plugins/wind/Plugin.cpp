#include "Wind.h"

#include <weft/PluginApi.h>

namespace {

void registerWind(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::wind::Wind>(
        "wind", "Uniform force on every free particle, with an optional sinusoidal gust.");
}

}  // namespace

WEFT_PLUGIN("wind", "1.0.0", "The seed's wind force, with deterministic gusts", registerWind)
