#pragma once
// Writing files so that a failure never leaves a half-written one behind.

#include <filesystem>
#include <string>

namespace weft {

// Writes `content` to a temporary file in the same folder, flushes it, then renames it over
// `file`. On any failure the temporary is removed, `file` is untouched, and a
// std::runtime_error names the file and the reason.
void writeFileAtomically(const std::filesystem::path& file, const std::string& content);

}  // namespace weft
