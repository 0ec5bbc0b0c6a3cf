#pragma once
// The layout of a binary glTF (GLB) file, checked before assimp reads it: assimp trusts the
// chunk lengths, and a 63-byte file whose JSON chunk declares 2 GB had it allocate and clear
// that much (a finding of the GLB fuzzer). The header's total length must be the file's, and
// every chunk must fit in what is left of it (glTF 2.0, section "Binary glTF Layout").

#include <filesystem>
#include <string_view>

namespace weft {

// Whether the file, or the bytes of one, start with the GLB magic "glTF".
bool looksLikeGlb(const std::filesystem::path& file);
bool isGlb(std::string_view bytes);
// Throws BuildError("cloth.mesh") naming the file and the length that does not fit.
void checkGlbLayout(const std::filesystem::path& file);

}  // namespace weft
