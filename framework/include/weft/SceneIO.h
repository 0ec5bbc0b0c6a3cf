#pragma once
// YAML scenes: loading with every error located (file:line:column), and saving what
// loading reads back, atomically. The format is documented in docs/scene-format.md.

#include <weft/Registry.h>
#include <weft/Scene.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace weft {

// One problem found in a scene file. line and column are 1-based; 0 when unknown.
struct Diagnostic {
    std::string file;
    int line = 0;
    int column = 0;
    std::string message;

    std::string toString() const;  // "file:line:column: message"
};

// Thrown when a scene cannot be loaded; carries every problem found, not just the first.
class SceneError : public std::runtime_error {
public:
    explicit SceneError(std::vector<Diagnostic> diagnostics);
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

private:
    std::vector<Diagnostic> diagnostics_;
};

// Locates a problem found after loading in the scene's file, from what the exception says
// it concerns: a ParameterError's component and parameter (NAME.PARAM, else NAME), a
// BuildError's cloth key ("cloth.mesh", else "cloth"). The place comes from
// scene.sourceLocations; `fallbackKey` is used for any other exception, and when the file
// holds none of the keys. The message is the exception's what().
Diagnostic locateProblem(const Scene& scene, const std::exception& problem,
                         const std::string& fallbackKey = "cloth");
// A message placed at one key of scene.sourceLocations (a build note at "cloth.mesh"), or at
// the nearest part of the file that holds it ("cloth"); line and column are 0 when the file
// holds neither.
Diagnostic locateAt(const Scene& scene, const std::string& key, const std::string& message);

// The current scene format version (`weft: 1`).
inline constexpr int kSceneFormatVersion = 1;

// Parses YAML text; `file` names it in messages and anchors relative paths. Components
// come from the registry. Throws SceneError.
Scene parseScene(const std::string& text, const std::string& file, const Registry& registry);
// Reads and parses a file. Throws SceneError (an unreadable file is a diagnostic too).
Scene loadScene(const std::filesystem::path& file, const Registry& registry);

// The `description:` of a scene file, read without building anything (no registry): for a
// list of scenes. Empty when the file has none or cannot be read; never throws.
std::string sceneDescription(const std::filesystem::path& file);

// The YAML text of a scene: the cloth description, every component with all its
// parameters, and the events.
std::string sceneToYaml(const Scene& scene);
// Writes sceneToYaml to a temporary file beside `file`, then renames it over `file`: a
// failed save leaves the old file whole. Throws std::runtime_error naming the file.
void saveScene(const Scene& scene, const std::filesystem::path& file);

}  // namespace weft
