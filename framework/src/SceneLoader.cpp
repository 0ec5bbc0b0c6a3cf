// Reading YAML scenes. The loader never stops at the first problem: it checks every part of
// the file it can still make sense of and reports all problems at once, each at the place
// in the file that causes it, so that an author fixes a scene in one pass.
//
// This file is the driver: it reads the YAML text, hands each top-level section to its
// reader (SceneClothSection, SceneComponents, SceneEvents, SceneTracks), asks the scene for its
// problems as a whole (SceneProblems), and gives the loaded scene the places of its parts.

#include "SceneClothSection.h"
#include "SceneComponents.h"
#include "SceneEvents.h"
#include "ScenePlaces.h"
#include "SceneProblems.h"
#include "SceneReader.h"
#include "SceneSyntax.h"
#include "SceneTracks.h"

#include <weft/SceneIO.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace weft {

namespace {

using namespace detail;

const std::vector<std::string> kTopLevelKeys = {"weft",        "name",   "cloth",
                                                "integrator",  "forces", "colliders",
                                                "constraints", "events", "tracks",
                                                "description"};

void readVersion(SceneReader& reader, const Fields& root, Where rootWhere) {
    const Field* f = root.find("weft");
    if (!f) {
        reader.error(rootWhere, "missing `weft: " + std::to_string(kSceneFormatVersion) +
                                    "` (the scene format version) at the top of the scene");
        return;
    }
    const auto version = reader.integer(f->value, f->where(), "weft (the scene format version)");
    if (version && *version != kSceneFormatVersion)
        reader.error(f->where(), "scene format version " + std::to_string(*version) +
                                     " is not supported; this Weft reads version " +
                                     std::to_string(kSceneFormatVersion));
}

void readIntegrator(SceneReader& reader, ScenePlaces& places, const Registry& registry,
                    const Field& f, Scene& scene) {
    places.integrator = f.where();
    const std::size_t before = reader.errorCount();
    auto component = readComponent(reader, places, registry, f.value, f.where(),
                                   ComponentKind::Integrator, "integrator");
    scene.integrator = std::dynamic_pointer_cast<Integrator>(component);
    if (component && !scene.integrator)
        reader.error(f.where(), "integrator: '" + component->type() +
                                    "' does not derive from the integrator class");
    places.integratorReported = !scene.integrator && reader.errorCount() > before;
}

// Scene::sourceLocations, for the problems found after loading (locateProblem).
void recordPlaces(const ScenePlaces& places, Scene& scene) {
    auto located = [](Where w) { return SourceLocation{w.line, w.column}; };
    for (const auto& [key, where] : places.cloth) scene.sourceLocations[key] = located(where);
    for (Component* c : scene.components()) {
        if (const auto it = places.components.find(c); it != places.components.end())
            scene.sourceLocations[c->name()] = located(it->second);
        if (const auto it = places.parameters.find(c); it != places.parameters.end())
            for (const auto& [param, where] : it->second)
                scene.sourceLocations[c->name() + "." + param] = located(where);
    }
}

Scene readScene(const std::string& text, const std::string& file, const Registry& registry) {
    SceneReader reader(file);
    ScenePlaces places;
    Scene scene;
    scene.file = file;

    std::vector<YAML::Node> documents;
    try {
        documents = loadDocuments(text);
    } catch (const YAML::ParserException& e) {
        reportSyntaxError(reader, text, e);
        throw SceneError(reader.takeDiagnostics());
    } catch (const YAML::Exception& e) {
        reader.error(whereOf(e.mark), "cannot read YAML: " + e.msg);
        throw SceneError(reader.takeDiagnostics());
    }
    if (documents.empty() || documents.front().IsNull()) {
        reader.error({}, "the scene is empty; it needs at least `weft: " +
                             std::to_string(kSceneFormatVersion) + "`, `cloth` and `integrator`");
        throw SceneError(reader.takeDiagnostics());
    }
    if (documents.size() > 1)
        reader.error(whereOf(documents[1]),
                     "a scene file holds one YAML document; a second one starts here");

    const YAML::Node& root = documents.front();
    places.root = whereOf(root);
    const auto fields = reader.readMap(root, places.root, "the scene");
    if (!fields) throw SceneError(reader.takeDiagnostics());
    reader.checkKeys(*fields, kTopLevelKeys, "the scene");

    readVersion(reader, *fields, places.root);
    if (const Field* f = fields->find("name"))
        if (const auto name = reader.text(*f, "name")) scene.name = *name;
    if (const Field* f = fields->find("description"))
        if (const auto text = reader.text(*f, "description")) scene.description = *text;

    if (const Field* f = fields->find("cloth"))
        readCloth(reader, *f, scene.cloth, places.cloth);
    else
        reader.error(places.root,
                     "missing `cloth` (a grid or a mesh, with its masses and springs)");

    if (const Field* f = fields->find("integrator")) {
        readIntegrator(reader, places, registry, *f, scene);
    } else {
        reader.error(places.root,
                     "missing `integrator` (for example {type: semi_implicit_euler, dt: 0.001})");
        places.integratorReported = true;
    }
    readComponentList(reader, places, registry, *fields, ComponentKind::Force, scene.forces);
    readComponentList(reader, places, registry, *fields, ComponentKind::Collider, scene.colliders);
    readComponentList(reader, places, registry, *fields, ComponentKind::Constraint,
                      scene.constraints);
    if (const Field* f = fields->find("events")) readEvents(reader, *f, scene, places.events);
    if (const Field* f = fields->find("tracks")) readTracks(reader, *f, scene, places.tracks);

    reportSceneProblems(reader, places, scene);

    std::vector<Diagnostic> diagnostics = reader.takeDiagnostics();
    if (!diagnostics.empty()) {
        // The sections are read in a fixed order; the author reads the file top to bottom.
        std::stable_sort(diagnostics.begin(), diagnostics.end(),
                         [](const Diagnostic& a, const Diagnostic& b) {
                             return a.line != b.line ? a.line < b.line : a.column < b.column;
                         });
        throw SceneError(std::move(diagnostics));
    }
    recordPlaces(places, scene);
    return scene;
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file, const Registry& registry) {
    return readScene(text, file, registry);
}

Scene loadScene(const std::filesystem::path& file, const Registry& registry) {
    std::error_code error;
    if (std::filesystem::is_directory(file, error))
        throw SceneError({{file.string(), 0, 0,
                           "cannot read the scene: it is a folder, not a file"}});
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        const std::string reason = std::strerror(errno);
        throw SceneError({{file.string(), 0, 0, "cannot read the scene file: " + reason}});
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw SceneError({{file.string(), 0, 0, "cannot read the scene file: read failed"}});
    return parseScene(text.str(), file.string(), registry);
}

}  // namespace weft

namespace weft {

std::string sceneDescription(const std::filesystem::path& file) {
    try {
        std::ifstream in(file, std::ios::binary);
        if (!in) return {};
        const YAML::Node root = YAML::Load(in);
        if (!root.IsMap()) return {};
        const YAML::Node description = root["description"];
        return description && description.IsScalar() ? description.as<std::string>()
                                                     : std::string();
    } catch (...) {
        return {};
    }
}

}  // namespace weft
