#include "RebasePath.h"

namespace weft::editor {

std::string rebasePath(const std::string& path, const std::filesystem::path& from,
                       const std::filesystem::path& to) {
    if (path.empty() || std::filesystem::path(path).is_absolute() || from == to) return path;
    const auto absolute = std::filesystem::weakly_canonical(from / path);
    return std::filesystem::path(absolute)
        .lexically_relative(std::filesystem::weakly_canonical(to))
        .string();
}

}  // namespace weft::editor
