#pragma once
// The text a front end shows for a failed step: the SimulationError's message, followed by
// the plugin file of the component to blame, so that a plugin author sees at once whose
// code failed ("... threw in step: the gust table ran out (type faulty_step, from plugin
// /path/weft_faulty.so)").

#include <weft/Registry.h>
#include <weft/Simulation.h>

#include <string>

namespace weft {

std::string stepFailureText(const SimulationError& error, const Registry& registry);

}  // namespace weft
