#pragma once
// Wavefront OBJ export of the cloth as it is now: `v`, `vt`, `vn` and `f v/vt/vn` lines.

#include <weft/Cloth.h>

#include <filesystem>
#include <string>

namespace weft {

std::string clothToObj(const Cloth& cloth, const std::string& comment = {});
// Atomic write (see AtomicFile.h); throws std::runtime_error naming the file.
void writeObj(const std::filesystem::path& file, const Cloth& cloth,
              const std::string& comment = {});

}  // namespace weft
