#pragma once
// The mesh fuzzer's code path, shared with the regression test that replays its findings:
// bytes written to a file with the format's extension and built into a cloth through
// buildCloth (Weft's PLY reader or assimp's import, welding, springs from edges and adjacent
// triangles, masses), exactly as a scene's `cloth.mesh` is.

#include "SceneInput.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace weft::fuzz {

// Builds the cloth of an existing mesh file with the default springs and a total mass of
// 1 kg. Refused: a BuildError. Loaded: a cloth that satisfies clothInvariantProblem.
// Throws FuzzFinding otherwise.
InputResult runMeshFile(const std::filesystem::path& file);

// Writes bytes to a file of this process in the temporary folder, named input.EXTENSION
// (obj, ply, stl, gltf, glb: the loader picks the reader by the extension), then runMeshFile.
InputResult runMeshInput(std::string_view bytes, const std::string& extension);

}  // namespace weft::fuzz
