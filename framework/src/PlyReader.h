#pragma once
// Weft's own PLY reader (ASCII, binary little- and big-endian), used by the mesh loader
// instead of assimp's. Assimp trusts a PLY header: a header that does not match its data made
// it hang, crash or ask for gigabytes, and the fuzzer found one more such file at every run.
// This reader trusts nothing it has not checked: every element's count against the bytes
// left in the file before anything is allocated for it (a binary item takes at least its
// fixed size, an ASCII item at least two bytes a value), every list's count against what is
// left of its line (ASCII) or of the file (binary), every face index against the vertex
// count, every number strictly (the whole word, in its type's range), every position, colour
// and texture coordinate finite.
//
// What a cloth takes from the file: the vertex element's x, y and z, its colours (red, green,
// blue, alpha, or r, g, b) and texture coordinates (u or s, v or t; also tx, ty, texture_u,
// texture_v) where it has them, and the face element's vertex_indices (or vertex_index)
// lists. Every other element and property is read, checked and skipped.

#include <weft/Types.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace weft {

struct PlyMesh {
    std::vector<Vec3> positions;  // in the file's vertex order
    // Per vertex, as assimp scaled them (so that a scene's `pins: {color: ...}` selects the
    // vertices it did): a float as it is, an uchar over 255, ...; a channel the file lacks is
    // 0. Empty when the vertices have no colour property.
    std::vector<Vec3> colors;
    std::vector<Vec2> uvs;  // empty when the vertices have no texture coordinate
    // The faces with three corners or more, triangulated as assimp's Triangulate step does
    // for a cloth: a triangle as it is, a quad fanned from its concave corner (from its first
    // when convex), a larger polygon fanned from its first corner. Faces of one or two
    // corners are points and lines, not cloth.
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

// True when the file is to be read as PLY: the extension .ply (any case), or content that
// starts with the magic line `ply` (which assimp would read as PLY whatever its extension).
bool looksLikePly(const std::filesystem::path& file);

// Throws BuildError ("cloth.mesh") naming the file, the place (the header line; the data's
// line and item for ASCII, the item and its byte for binary) and what was expected.
PlyMesh readPly(const std::filesystem::path& file);

}  // namespace weft
