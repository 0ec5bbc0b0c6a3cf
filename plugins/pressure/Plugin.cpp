#include "Pressure.h"

#include <weft/PluginApi.h>

namespace {

void registerPressure(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::pressure::Pressure>(
        "pressure",
        "Gas pressure inside a closed cloth: a fixed overpressure or an ideal gas, p = n R T / V.");
}

}  // namespace

WEFT_PLUGIN("pressure", "1.0.0", "Pressure of a gas inside a closed cloth (pillows, balloons)",
            registerPressure)
