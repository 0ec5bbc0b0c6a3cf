#include "SceneLoading.h"

#include <weft/ClothBuilder.h>
#include <weft/SceneIO.h>

#include <iostream>

namespace weft::cli {

std::unique_ptr<LoadedScene> loadRunnableScene(const std::string& file, const Registry& registry,
                                               const std::vector<std::string>& assignments) {
    auto loaded = std::make_unique<LoadedScene>();
    try {
        loaded->scene = loadScene(file, registry);
    } catch (const SceneError& e) {
        for (const Diagnostic& d : e.diagnostics()) std::cerr << d.toString() << "\n";
        return nullptr;
    }
    bool ok = true;
    for (const std::string& assignment : assignments) {
        try {
            loaded->scene.setFromAssignment(assignment);
        } catch (const ParameterError& e) {
            std::cerr << "--set " << e.what() << "\n";
            ok = false;
        }
    }
    if (!ok) return nullptr;
    try {
        loaded->simulation = std::make_unique<Simulation>(loaded->scene);
    } catch (const BuildError& e) {
        const char* part = loaded->scene.cloth.mesh.empty() ? "cloth" : "cloth.mesh";
        std::cerr << locateProblem(loaded->scene, e.what(), part).toString() << "\n";
        return nullptr;
    } catch (const ParameterError& e) {
        std::cerr << locateProblem(loaded->scene, e.what(), "cloth").toString() << "\n";
        return nullptr;
    }
    return loaded;
}

}  // namespace weft::cli
