#include "SceneLoading.h"

#include <weft/ClothBuilder.h>
#include <weft/SceneIO.h>

#include <iostream>
#include <new>

namespace weft::cli {

std::unique_ptr<LoadedScene> loadRunnableScene(const std::string& file, const Registry& registry,
                                               const std::vector<std::string>& assignments) {
    auto loaded = std::make_unique<LoadedScene>();
    try {
        loaded->scene = loadScene(file, registry);
    } catch (const SceneError& e) {
        for (const Diagnostic& d : e.diagnostics()) std::cerr << d.toString() << "\n";
        return nullptr;
    } catch (const std::exception& e) {  // a plugin's code threw while the scene was read
        std::cerr << file << ": " << e.what() << "\n";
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
    } catch (const std::bad_alloc&) {
        std::cerr << locateProblem(loaded->scene, "cloth: not enough memory to build the cloth")
                         .toString()
                  << "\n";
        return nullptr;
    } catch (const std::exception& e) {
        std::cerr << locateProblem(loaded->scene, e.what(), "cloth").toString() << "\n";
        return nullptr;
    }
    // Loaded, with what was read under an old name (response: seed, now stop) and what the
    // builder worked around (degenerate triangles dropped, ...).
    auto warn = [&loaded](const std::string& note, const std::string& fallbackKey) {
        Diagnostic d = locateProblem(loaded->scene, note, fallbackKey);
        d.message = "warning: " + d.message;
        std::cerr << d.toString() << "\n";
    };
    for (const Component* component : loaded->scene.components())
        for (const std::string& note : component->params().notes()) warn(note, component->name());
    const char* part = loaded->scene.cloth.mesh.empty() ? "cloth" : "cloth.mesh";
    for (const std::string& note : loaded->simulation->buildNotes()) warn(note, part);
    return loaded;
}

}  // namespace weft::cli
