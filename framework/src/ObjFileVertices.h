#pragma once
// The positions of an OBJ file's `v` lines, in file order: what numbers a cloth's particles
// as the file numbers its vertices. Assimp hands an OBJ over as one vertex per face corner and
// keeps no trace of the `v` line each came from; matching its positions to these (read with
// assimp's own number parser, so that both give the same bits) recovers it.

#include <weft/Types.h>

#include <filesystem>
#include <vector>

namespace weft {

std::vector<Vec3> objFileVertices(const std::filesystem::path& file);

}  // namespace weft
