#pragma once
// Loading the registry the same way for every subcommand.

#include <weft/Registry.h>

#include <memory>
#include <string>
#include <vector>

namespace weft::cli {

// Loads the plugins from the --plugin-dir values, WEFT_PLUGIN_PATH and the standard plugin
// directory. Files that failed are reported on stderr unless quiet.
std::unique_ptr<Registry> loadRegistry(const std::vector<std::string>& pluginDirs, bool quiet);

}  // namespace weft::cli
