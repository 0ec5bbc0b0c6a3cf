#pragma once
// What the mesh readers (PLY, STL, glTF) and the mesh loader share about a file: its
// extension, its bytes, and the little-endian words of binary formats.

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace weft {

// The file's extension with its dot, in lower case: ".obj" for "Cloth.OBJ".
inline std::string lowerCaseExtension(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

// `extension` with its dot and in lower case (".obj"); the file's in any case (".OBJ").
inline bool hasExtension(const std::filesystem::path& file, const std::string& extension) {
    return lowerCaseExtension(file) == extension;
}

// The whole file; empty when it cannot be read (the loader has checked that it exists).
inline std::string readFileBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The unsigned 32-bit word at `bytes`, least significant byte first (STL, GLB).
inline std::uint32_t littleEndian32(const unsigned char* bytes) {
    return std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 | std::uint32_t(bytes[2]) << 16 |
           std::uint32_t(bytes[3]) << 24;
}
inline std::uint32_t littleEndian32(const char* bytes) {
    return littleEndian32(reinterpret_cast<const unsigned char*>(bytes));
}

}  // namespace weft
