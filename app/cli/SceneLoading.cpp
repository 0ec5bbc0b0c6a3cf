#include "SceneLoading.h"

#include <weft/ClothBuilder.h>
#include <weft/SceneIO.h>

#include <iostream>
#include <new>

namespace weft::cli {

std::unique_ptr<LoadedScene> loadRunnableScene(const std::string& file, const Registry& registry,
                                               const std::vector<std::string>& assignments,
                                               std::ostream& messages) {
    auto loaded = std::make_unique<LoadedScene>();
    try {
        loaded->scene = loadScene(file, registry);
    } catch (const SceneError& e) {
        for (const Diagnostic& d : e.diagnostics()) messages << d.toString() << "\n";
        return nullptr;
    } catch (const std::exception& e) {  // a plugin's code threw while the scene was read
        messages << file << ": " << e.what() << "\n";
        return nullptr;
    }
    bool ok = true;
    for (const std::string& assignment : assignments) {
        try {
            loaded->scene.setFromAssignment(assignment);
        } catch (const ParameterError& e) {
            messages << "--set " << e.what() << "\n";
            ok = false;
        }
    }
    if (!ok) return nullptr;
    try {
        loaded->simulation = std::make_unique<Simulation>(loaded->scene);
    } catch (const BuildError& e) {
        const char* part = loaded->scene.cloth.mesh.empty() ? "cloth" : "cloth.mesh";
        messages << locateProblem(loaded->scene, e, part).toString() << "\n";
        return nullptr;
    } catch (const ParameterError& e) {
        messages << locateProblem(loaded->scene, e, "cloth").toString() << "\n";
        return nullptr;
    } catch (const std::bad_alloc&) {
        messages << locateAt(loaded->scene, "cloth", "cloth: not enough memory to build the cloth")
                        .toString()
                 << "\n";
        return nullptr;
    } catch (const std::exception& e) {
        messages << locateProblem(loaded->scene, e, "cloth").toString() << "\n";
        return nullptr;
    }
    // Loaded, with what was read under an old name (response: seed, now stop), placed at the
    // parameter, and what the builder worked around (degenerate triangles dropped, ...).
    auto warn = [&loaded, &messages](const std::string& key, const std::string& note) {
        Diagnostic d = locateAt(loaded->scene, key, note);
        d.message = "warning: " + d.message;
        messages << d.toString() << "\n";
    };
    for (const Component* component : loaded->scene.components())
        for (const ParameterSet::Note& note : component->params().notes())
            warn(component->name() + "." + note.parameter, note.text);
    const char* part = loaded->scene.cloth.mesh.empty() ? "cloth" : "cloth.mesh";
    for (const std::string& note : loaded->simulation->buildNotes()) warn(part, note);
    return loaded;
}

}  // namespace weft::cli
