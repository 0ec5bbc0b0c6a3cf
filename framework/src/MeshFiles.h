#pragma once
// What the mesh readers (PLY, STL) and the mesh loader share about a file: its extension,
// and its bytes.

#include <algorithm>
#include <cctype>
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

}  // namespace weft
