#pragma once
// Whether a file an input names lies inside a folder: the fuzzers read only such files, so
// that an input cannot make them read the machine's.

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace weft::fuzz {

// `file` relative to `base` unless absolute.
inline bool isInsideFolder(std::filesystem::path file, const std::filesystem::path& base,
                           const std::filesystem::path& folder) {
    if (file.is_relative()) file = base / file;
    std::error_code error;
    const auto canonical = std::filesystem::weakly_canonical(file, error);
    if (error) return false;
    const auto root = std::filesystem::weakly_canonical(folder, error);
    if (error) return false;
    const auto [rootEnd, fileAt] =
        std::mismatch(root.begin(), root.end(), canonical.begin(), canonical.end());
    return rootEnd == root.end();
}

}  // namespace weft::fuzz
