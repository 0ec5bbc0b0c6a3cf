#pragma once
// The writer of each export format, for makeAnimationWriter (AnimationExport.cpp), which
// checks the path before it makes one.

#include <weft/AnimationExport.h>

#include <filesystem>
#include <memory>

namespace weft {

std::unique_ptr<AnimationWriter> makeObjFramesWriter(const std::filesystem::path& folder);
std::unique_ptr<AnimationWriter> makePc2Writer(const std::filesystem::path& file);
std::unique_ptr<AnimationWriter> makeMddWriter(const std::filesystem::path& file,
                                               const ExportOptions& options);
std::unique_ptr<AnimationWriter> makeGltfWriter(const std::filesystem::path& file,
                                                const ExportOptions& options, bool binary);
std::unique_ptr<AnimationWriter> makeUsdaWriter(const std::filesystem::path& file,
                                                const ExportOptions& options);

}  // namespace weft
