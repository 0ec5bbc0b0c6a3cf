#include "AnimationWriters.h"

#include <weft/AnimationExport.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <random>
#include <system_error>

namespace weft {

AnimationWriter::~AnimationWriter() = default;

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

// Whether a file can be made in `folder`: tried with a file of a name nobody uses, removed
// at once, so that a run never simulates for an hour to fail at the write.
bool takesFiles(const std::filesystem::path& folder) {
    std::random_device seed;
    const std::filesystem::path probe =
        folder / (".weft-export-check-" + std::to_string(seed()) + ".tmp");
    {
        std::ofstream out(probe, std::ios::binary);
        if (!out) return false;
    }
    std::error_code ignored;
    std::filesystem::remove(probe, ignored);
    return true;
}

}  // namespace

ExportFormat exportFormatFor(const std::filesystem::path& path) {
    const std::string text = path.string();
    std::error_code error;
    if (text.empty())
        throw ExportError("the export path is empty: give a folder (OBJ per frame) or a file "
                          "ending in .pc2, .mdd, .glb, .gltf or .usda");
    if (text.back() == '/' || std::filesystem::is_directory(path, error) ||
        path.extension().empty())
        return ExportFormat::ObjFrames;
    const std::string extension = lowerExtension(path);
    if (extension == ".pc2") return ExportFormat::Pc2;
    if (extension == ".mdd") return ExportFormat::Mdd;
    if (extension == ".gltf") return ExportFormat::Gltf;
    if (extension == ".glb") return ExportFormat::Glb;
    if (extension == ".usda") return ExportFormat::Usda;
    throw ExportError("cannot export to '" + text + "': unknown format '" +
                      path.extension().string() +
                      "'; give a folder (OBJ per frame) or a file ending in .pc2, .mdd, .glb, "
                      ".gltf or .usda");
}

const char* exportFormatName(ExportFormat format) {
    switch (format) {
    case ExportFormat::ObjFrames: return "OBJ frames";
    case ExportFormat::Pc2: return "PC2";
    case ExportFormat::Mdd: return "MDD";
    case ExportFormat::Gltf: return "glTF";
    case ExportFormat::Glb: return "glTF binary";
    case ExportFormat::Usda: return "USDA";
    }
    return "unknown";
}

const char* exportFormatExtension(ExportFormat format) {
    switch (format) {
    case ExportFormat::ObjFrames: return "";
    case ExportFormat::Pc2: return ".pc2";
    case ExportFormat::Mdd: return ".mdd";
    case ExportFormat::Gltf: return ".gltf";
    case ExportFormat::Glb: return ".glb";
    case ExportFormat::Usda: return ".usda";
    }
    return "";
}

std::unique_ptr<AnimationWriter> makeAnimationWriter(const std::filesystem::path& path,
                                                     const ExportOptions& options) {
    const ExportFormat format = exportFormatFor(path);
    if (!(options.frameRate > 0) || !(options.frameRate <= 1e6))
        throw ExportError("the export's frame rate must be above 0 and at most 1e6 frames per "
                          "second (it is " +
                          std::to_string(options.frameRate) + ")");
    std::error_code error;
    if (format == ExportFormat::ObjFrames) {
        std::filesystem::create_directories(path, error);
        if (error)
            throw ExportError("cannot create export folder '" + path.string() +
                              "': " + error.message());
        if (!takesFiles(path))
            throw ExportError("cannot write in export folder '" + path.string() + "'");
        return makeObjFramesWriter(path);
    }
    const std::filesystem::path folder =
        path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    if (!std::filesystem::is_directory(folder, error))
        throw ExportError("cannot export to '" + path.string() + "': the folder '" +
                          folder.string() + "' does not exist");
    if (std::filesystem::is_directory(path, error))
        throw ExportError("cannot export to '" + path.string() + "': it is a folder");
    if (!takesFiles(folder))
        throw ExportError("cannot export to '" + path.string() + "': the folder '" +
                          folder.string() + "' cannot be written");
    switch (format) {
    case ExportFormat::Pc2: return makePc2Writer(path);
    case ExportFormat::Mdd: return makeMddWriter(path, options);
    case ExportFormat::Gltf: return makeGltfWriter(path, options, false);
    case ExportFormat::Glb: return makeGltfWriter(path, options, true);
    case ExportFormat::Usda: return makeUsdaWriter(path, options);
    case ExportFormat::ObjFrames: break;
    }
    return makeObjFramesWriter(path);
}

}  // namespace weft
