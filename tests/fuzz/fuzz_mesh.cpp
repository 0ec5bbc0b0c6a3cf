// libFuzzer harness: bytes as a mesh file of the format WEFT_FUZZ_MESH_EXTENSION (obj, ply,
// stl, gltf or glb), built into a cloth (MeshInput.h describes the path). Run with
// tests/fuzz/run.sh; see docs/reliability.md.

#include "FuzzFinding.h"
#include "MeshInput.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

// The seeds are a few hundred bytes; a megabyte of mesh is tens of thousands of triangles.
constexpr std::size_t kMaxInputBytes = 1024 * 1024;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > kMaxInputBytes) return -1;  // not added to the corpus
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        weft::fuzz::runMeshInput(bytes, WEFT_FUZZ_MESH_EXTENSION);
    } catch (const weft::fuzz::FuzzFinding& finding) {
        std::fprintf(stderr, "fuzz_mesh finding: %s\n", finding.what());
        std::abort();
    }
    return 0;
}
