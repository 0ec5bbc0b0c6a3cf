#include "AnimationWriters.h"

#include <weft/AnimationExport.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <system_error>
#include <unistd.h>

namespace weft {

AnimationWriter::~AnimationWriter() = default;

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

// Whether a file can be made in the folder of `file`: tried with a file of a name nobody
// uses, removed at once, so that a run never simulates for an hour to fail at the write.
// Throws ExportError worded as the write's own failure would be (AtomicFile.cpp).
void checkWritable(const std::filesystem::path& file) {
    const std::filesystem::path folder =
        file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
    std::random_device seed;
    const std::filesystem::path probe =
        folder / (".weft-export-check-" + std::to_string(seed()) + ".tmp");
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
        throw ExportError("cannot write " + file.string() + ": cannot create a file in " +
                          folder.string() + ": " + std::strerror(errno));
    ::close(fd);
    ::unlink(probe.c_str());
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
        checkWritable(path / "frame_00000.obj");
        return makeObjFramesWriter(path);
    }
    const std::filesystem::path folder =
        path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    if (!std::filesystem::is_directory(folder, error))
        throw ExportError("cannot export to '" + path.string() + "': the folder '" +
                          folder.string() + "' does not exist");
    if (std::filesystem::is_directory(path, error))
        throw ExportError("cannot export to '" + path.string() + "': it is a folder");
    checkWritable(path);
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
