// weft validate: every problem of a scene, each with file:line:column.

#include "Arguments.h"
#include "Commands.h"
#include "ExitCodes.h"
#include "PluginLoading.h"
#include "SceneLoading.h"

#include <iostream>

namespace weft::cli {

int validateCommand(const std::vector<std::string>& rawArgs) {
    std::optional<Arguments> parsed;
    try {
        parsed.emplace(rawArgs, std::set<std::string>{"--plugin-dir", "--set"},
                       std::set<std::string>{"--quiet"});
        if (parsed->positionals().size() != 1) throw UsageError("validate takes one scene file");
    } catch (const UsageError& e) {
        std::cerr << "weft validate: " << e.what() << "\n";
        return kExitBadInput;
    }
    const std::string file = parsed->positionals().front();
    auto registry = loadRegistry(parsed->values("--plugin-dir"), parsed->has("--quiet"));
    auto loaded = loadRunnableScene(file, *registry, parsed->values("--set"));
    if (!loaded) return kExitBadInput;
    const Cloth& cloth = loaded->simulation->cloth();
    std::cout << file << ": ok: " << cloth.particleCount() << " particles, " << cloth.springs.size()
              << " springs, " << cloth.triangles.size() << " triangles, "
              << loaded->scene.components().size() << " components, " << loaded->scene.events.size()
              << " events\n";
    return kExitSuccess;
}

}  // namespace weft::cli
