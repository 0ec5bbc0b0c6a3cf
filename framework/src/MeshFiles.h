#pragma once
// What the mesh readers (PLY, STL) and the mesh loader share about a file: whether its name
// ends in an extension, and its bytes.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace weft {

// `extension` with its dot and in lower case (".obj"); the file's in any case (".OBJ").
inline bool hasExtension(const std::filesystem::path& file, const std::string& extension) {
    std::string own = file.extension().string();
    std::transform(own.begin(), own.end(), own.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return own == extension;
}

// The whole file; empty when it cannot be read (the loader has checked that it exists).
inline std::string readFileBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace weft
