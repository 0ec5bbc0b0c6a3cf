#pragma once
// A PLY file's header and data checked against each other before assimp reads it. Assimp 5.2
// trusts the header: a header without `end_header` makes it loop forever (ASCII) or read
// past the end of its buffer (binary), element counts larger than the data make it read
// past the end too, and a face without corners fails an assertion that aborts the program.
// A few bytes of such a file would hang or crash the program that opens it, so the layout
// is walked here first, which costs one pass over the file.

#include <filesystem>

namespace weft {

// True when assimp will read the file as PLY: the extension .ply (any case), or content that
// starts with the magic line `ply`.
bool looksLikePly(const std::filesystem::path& file);

// Throws BuildError naming the file and the first problem: a malformed `format`, `element`
// or `property` line (or a line that starts with a carriage return), an element declared
// twice, no `end_header`, data that ends before every element the header declares, a face
// without corners, an ASCII list whose count is missing from its line, or an ASCII number
// too long for assimp to read once. Other header lines pass, as assimp skips them; like
// assimp, the check ends an element's properties at the first line that is not one.
void checkPlyLayout(const std::filesystem::path& file);

}  // namespace weft
