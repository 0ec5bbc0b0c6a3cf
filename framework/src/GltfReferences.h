#pragma once
// The references inside a glTF 2.0 file (.gltf or .glb), checked before assimp reads it.
// Assimp's glTF reader follows an index (a primitive's POSITION accessor, a node's child, an
// accessor's buffer view) without checking that what it names exists, and reads an accessor
// without checking that it fits in its buffer: a primitive without POSITION crashed it (a
// finding of the glTF fuzzer). The file is parsed by tinygltf (its images left undecoded),
// then every index is checked against what it indexes, every accessor and buffer view
// against the bytes under it, and the nodes against forming trees.

#include <filesystem>

namespace weft {

// Whether the file is to be checked as glTF: the extension .gltf or .glb, or the GLB magic.
bool looksLikeGltf(const std::filesystem::path& file);

// Throws BuildError("cloth.mesh") naming the file and the first reference that does not hold
// ("mesh 0, primitive 0: no POSITION attribute"), or tinygltf's reason for not reading it.
void checkGltfReferences(const std::filesystem::path& file);

}  // namespace weft
