#include "PluginLoading.h"

#include <iostream>

namespace weft::cli {

std::unique_ptr<Registry> loadRegistry(const std::vector<std::string>& pluginDirs, bool quiet) {
    auto registry = std::make_unique<Registry>();
    std::vector<std::filesystem::path> dirs(pluginDirs.begin(), pluginDirs.end());
    registry->loadDirectories(Registry::searchPath(dirs));
    if (!quiet)
        for (const PluginFileInfo& file : registry->files())
            if (file.status != PluginStatus::Loaded)
                std::cerr << "weft: warning: plugin " << file.file.string() << ": "
                          << pluginStatusName(file.status) << ": " << file.message << "\n";
    return registry;
}

}  // namespace weft::cli
