#pragma once
// `weft sweep --commands`: one self-contained `weft run` command line per run of a sweep, for
// GNU parallel, xargs -P or any scheduler. Each makes its run's folder and writes what the
// sweep keeps there (not a manifest: that is `weft sweep --index`'s).

#include "SweepPlan.h"

#include <weft/Scene.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace weft::cli {

void printRunCommands(std::ostream& out, const SweepPlan& plan, const Scene& scene,
                      const std::filesystem::path& folder,
                      const std::vector<std::string>& pluginDirs);

}  // namespace weft::cli
