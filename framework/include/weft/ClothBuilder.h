#pragma once
// Turns a ClothSpec into a Cloth: the grid generator, mesh loading through assimp (welded
// vertices, structural springs from edges, shear and bend springs across adjacent
// triangles), masses, and the scene's authored springs.

#include <weft/Cloth.h>
#include <weft/ClothSpec.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace weft {

// A cloth that cannot be built; the message names the file and what is wrong.
class BuildError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Builds the cloth; relative mesh paths resolve against baseDirectory (the scene's folder).
Cloth buildCloth(const ClothSpec& spec, const std::filesystem::path& baseDirectory);

// The pieces, for tests and for other builders.
// Positions, uv and triangles of a grid (no springs, no masses).
Cloth buildGridGeometry(const GridSpec& grid);
// Positions, uv and triangles of a mesh file, duplicate vertices welded (no springs, no masses).
Cloth loadMeshGeometry(const std::filesystem::path& file);
// Springs of the enabled classes: for a grid from its rows and columns, for a mesh from its
// triangles. Rest lengths from the current positions.
void addGridSprings(Cloth& cloth, const GridSpec& grid, const ClothSpec& spec);
void addMeshSprings(Cloth& cloth, const ClothSpec& spec);
// Masses from the spec's mode (sets mass and invMass; nothing is pinned).
void assignMasses(Cloth& cloth, const MassSpec& mass);

}  // namespace weft
