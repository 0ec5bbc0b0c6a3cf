// Placing a problem found after loading (building the cloth, attaching a component) in the
// scene's file. The exception says what it concerns in fields of its own; the loader wrote
// down where each of those parts was written (Scene::sourceLocations).

#include <weft/ClothBuilder.h>
#include <weft/SceneIO.h>

namespace weft {

namespace {

// Where `key` was written or, when the file does not hold it, the part that holds it: a
// parameter left at its default is placed at its component ("pins.vertices", then "pins"),
// a cloth part at the cloth.
const SourceLocation* placeOf(const Scene& scene, std::string key) {
    while (!key.empty()) {
        const auto found = scene.sourceLocations.find(key);
        if (found != scene.sourceLocations.end()) return &found->second;
        const auto dot = key.rfind('.');
        if (dot == std::string::npos) break;
        key.resize(dot);
    }
    return nullptr;
}

Diagnostic diagnosticAt(const Scene& scene, const SourceLocation* place,
                        const std::string& message) {
    Diagnostic d;
    d.file = scene.file.string();
    d.message = message;
    if (place) {
        d.line = place->line;
        d.column = place->column;
    }
    return d;
}

// The key of scene.sourceLocations that an exception concerns; empty when it says none.
std::string keyOf(const std::exception& problem) {
    if (const auto* error = dynamic_cast<const ParameterError*>(&problem)) {
        if (error->component().empty()) return {};  // a bare parameter name is no key
        return error->parameter().empty() ? error->component()
                                          : error->component() + "." + error->parameter();
    }
    if (const auto* error = dynamic_cast<const BuildError*>(&problem)) return error->key();
    return {};
}

}  // namespace

Diagnostic locateProblem(const Scene& scene, const std::exception& problem,
                         const std::string& fallbackKey) {
    const std::string key = keyOf(problem);
    const SourceLocation* place = key.empty() ? nullptr : placeOf(scene, key);
    if (!place) place = placeOf(scene, fallbackKey);
    return diagnosticAt(scene, place, problem.what());
}

Diagnostic locateAt(const Scene& scene, const std::string& key, const std::string& message) {
    return diagnosticAt(scene, placeOf(scene, key), message);
}

}  // namespace weft
