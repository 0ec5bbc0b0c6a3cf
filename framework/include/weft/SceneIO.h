#pragma once
// YAML scenes: loading with every error located (file:line:column), and saving what
// loading reads back, atomically. The format is documented in docs/scene-format.md.

#include <weft/Registry.h>
#include <weft/Scene.h>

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

// Locates a problem found after loading (a BuildError, or a ParameterError from attach) in
// the scene's file: the message's leading `NAME.PARAM`, `NAME` or "cloth" key picks the
// place from scene.sourceLocations; `fallbackKey` is used when the message names none.
Diagnostic locateProblem(const Scene& scene, const std::string& message,
                         const std::string& fallbackKey = "cloth");

// The current scene format version (`weft: 1`).
inline constexpr int kSceneFormatVersion = 1;

// Parses YAML text; `file` names it in messages and anchors relative paths. Components
// come from the registry. Throws SceneError.
Scene parseScene(const std::string& text, const std::string& file, const Registry& registry);
// Reads and parses a file. Throws SceneError (an unreadable file is a diagnostic too).
Scene loadScene(const std::filesystem::path& file, const Registry& registry);

// The YAML text of a scene: the cloth description, every component with all its
// parameters, and the events.
std::string sceneToYaml(const Scene& scene);
// Writes sceneToYaml to a temporary file beside `file`, then renames it over `file`: a
// failed save leaves the old file whole. Throws std::runtime_error naming the file.
void saveScene(const Scene& scene, const std::filesystem::path& file);

}  // namespace weft
