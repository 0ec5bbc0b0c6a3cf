#pragma once
// Writing a simulated cloth's frames for other tools, in a format picked from the export
// path: a folder of OBJ files (one per frame), a PC2 or MDD point cache (the particles'
// positions per frame, in the mesh file's vertex order, which Blender's Mesh Cache, Maya and
// Houdini apply to the original mesh), a glTF 2.0 file (one mesh animated by morph targets,
// for the web and any glTF viewer) or a USD stage in text form (points sampled over time).
//
// A writer receives the frames one by one; formats that are one file write it in finish(),
// atomically (AtomicFile.h): a failed or cancelled export leaves no file, and an older file
// of that name whole.

#include <weft/Cloth.h>
#include <weft/RenderMesh.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace weft {

enum class ExportFormat { ObjFrames, Pc2, Mdd, Gltf, Glb, Usda };

// A path that cannot take the export (an unknown extension, a folder that does not exist or
// cannot be written); the message names the path and what would work.
class ExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The format a path asks for: `.pc2`, `.mdd`, `.gltf`, `.glb`, `.usda` (any case); a path
// without an extension, ending in a separator or naming a folder is a folder of OBJ files.
// Throws ExportError for any other extension.
ExportFormat exportFormatFor(const std::filesystem::path& path);
// "OBJ frames", "PC2", "MDD", "glTF", "glTF binary", "USDA".
const char* exportFormatName(ExportFormat format);
// The extensions, for a file dialog's filter: ".pc2", ... (empty for ObjFrames).
const char* exportFormatExtension(ExportFormat format);

struct ExportOptions {
    // Frames per second of the exported animation: the time between two frames in glTF and
    // MDD, the time codes per second in USD.
    double frameRate = 30.0;
    // Colliders beside the cloth, in the formats that hold several meshes (glTF, USD).
    bool withColliders = false;
    // The scene's texture (sceneTexture in AnimationRecording.h), which glTF embeds as the
    // cloth's base colour when it is PNG or JPEG, the two image formats glTF knows. Empty:
    // none.
    std::filesystem::path texture;
};

// A collider's surface at one frame, named after its component.
struct ColliderSurface {
    std::string name;
    RenderMesh mesh;
};

class AnimationWriter {
public:
    virtual ~AnimationWriter();
    // Frame `frame` (0, 1, ...) of the animation. The cloth's particles and triangles are
    // those of the first frame throughout (tearing removes springs, never particles).
    virtual void addFrame(const Cloth& cloth, const std::vector<ColliderSurface>& colliders) = 0;
    // Writes what the frames make; throws std::runtime_error naming the file on failure.
    virtual void finish() = 0;
    // The frames received.
    virtual int frames() const = 0;
};

// Checks that `path` can take an export of its format (the folder exists or can be made, a
// file's folder exists and takes files) and returns its writer; throws ExportError before
// anything is written otherwise.
std::unique_ptr<AnimationWriter> makeAnimationWriter(const std::filesystem::path& path,
                                                     const ExportOptions& options);

}  // namespace weft
