#pragma once
// The sweep fuzzer's code path, shared with the regression test that replays its findings:
// bytes parsed as a sweep file (weft sweep's parseSweepFile); when its base scene lies in the
// readable folder and loads, the sweep planned against it (planSweep: each parameter found,
// each value checked, the runs counted), and the first and last runs' values set on the
// scene, which must take every value the plan accepted.

#include "SceneInput.h"

#include <weft/Registry.h>

#include <filesystem>
#include <string_view>

namespace weft::fuzz {

// The sweep is named sweepFolder/fuzz_sweep.yaml, so that its relative `scene:` resolves
// there; a base scene outside readableFolder is never read. Throws FuzzFinding.
InputResult runSweepInput(std::string_view bytes, const Registry& registry,
                          const std::filesystem::path& sweepFolder,
                          const std::filesystem::path& readableFolder);

}  // namespace weft::fuzz
