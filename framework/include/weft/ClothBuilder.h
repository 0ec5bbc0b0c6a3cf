#pragma once
// Turns a ClothSpec into a Cloth: the grid generator, mesh loading through assimp (welded
// vertices, structural springs from edges, shear and bend springs across adjacent
// triangles), masses, and the scene's authored springs.

#include <weft/Cloth.h>
#include <weft/ClothSpec.h>
#include <weft/MemoryBudget.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace weft {

// A cloth that cannot be built; the message names the file and what is wrong. key() is the
// part of the scene's `cloth:` it concerns, as Scene::sourceLocations names it ("cloth",
// "cloth.mesh", "cloth.grid"), so that a front end points at it without reading the message.
class BuildError : public std::runtime_error {
public:
    // A message alone: the front end places it where it thinks best.
    explicit BuildError(const std::string& message) : std::runtime_error(message) {}
    BuildError(std::string key, const std::string& message)
        : std::runtime_error(message), key_(std::make_shared<const std::string>(std::move(key))) {}

    // Empty for a message alone.
    const std::string& key() const {
        static const std::string none;
        return key_ ? *key_ : none;
    }

private:
    std::shared_ptr<const std::string> key_;  // shared: copying the exception cannot throw
};

// What a builder worked around to give a sound cloth, as warnings for the user: triangles
// without area or given twice (dropped), edges shared by more than two triangles. One
// sentence each, naming the file.
using BuildNotes = std::vector<std::string>;

// Builds the cloth; relative mesh paths resolve against baseDirectory (the scene's folder).
// A grid that would not fit in memory is refused (BuildError with the size) before anything
// is allocated. With `notes`, the warnings are appended there.
Cloth buildCloth(const ClothSpec& spec, const std::filesystem::path& baseDirectory);
Cloth buildCloth(const ClothSpec& spec, const std::filesystem::path& baseDirectory,
                 BuildNotes* notes);

// The pieces, for tests and for other builders.
// Positions, uv and triangles of a grid (no springs, no masses).
Cloth buildGridGeometry(const GridSpec& grid);
// Positions, uv and triangles of a mesh file, duplicate vertices welded (no springs, no masses).
// Triangles without area and repeated triangles are dropped (with a note); a file with no
// triangle left is refused.
Cloth loadMeshGeometry(const std::filesystem::path& file);
Cloth loadMeshGeometry(const std::filesystem::path& file, BuildNotes* notes);
// What a repeated triangle (the corners of an earlier one) is. For a cloth, the same area
// again: dropped, either way round. For a solid, the same face again when wound the same way
// round (dropped), but the face two touching parts share when wound the other way: kept, so
// that both parts stay closed.
enum class RepeatedTriangles { Drop, KeepReversed };
Cloth loadMeshGeometry(const std::filesystem::path& file, BuildNotes* notes,
                       RepeatedTriangles repeats);
// Springs of the enabled classes: for a grid from its rows and columns, for a mesh from its
// triangles. Rest lengths from the current positions.
void addGridSprings(Cloth& cloth, const GridSpec& grid, const ClothSpec& spec);
void addMeshSprings(Cloth& cloth, const ClothSpec& spec);
// Masses from the spec's mode (sets mass and invMass; nothing is pinned).
void assignMasses(Cloth& cloth, const MassSpec& mass);

// The memory, in bytes, that a grid cloth built from `spec` takes in a Simulation: particle
// arrays, springs and triangles, twice (the running cloth and the one kept for reset), plus
// the builder's temporaries. Exact arithmetic for any rows and cols (no overflow).
double gridClothBytes(const GridSpec& grid, const ClothSpec& spec);
// The same for a cloth from a mesh of `vertices` and `triangles`, from above (every edge
// counted as if no triangle shared it), with the temporaries of its springs' build.
double meshClothBytes(std::size_t vertices, std::size_t triangles, const ClothSpec& spec);

}  // namespace weft
