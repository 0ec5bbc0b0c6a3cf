#pragma once
// The frames of an export as meshes with fixed triangles and moving vertices: the cloth
// (split at its texture seams, TexturedSurface.h) and, when asked, each collider. What the
// formats that store meshes (glTF, USD) write once every frame is in.

#include <weft/AnimationExport.h>
#include <weft/TexturedSurface.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace weft {

struct MeshAnimation {
    std::string name;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<Vec2> uv;  // per vertex; empty for a collider
    // Per triangle corner, for a cloth whose seams are not split (Seams::PerCorner);
    // empty otherwise.
    std::vector<Vec2> cornerUV;
    std::vector<std::vector<Vec3>> positions;  // per frame, per vertex
    std::vector<std::vector<Vec3>> normals;    // per frame, per vertex

    std::size_t vertexCount() const { return positions.empty() ? 0 : positions.front().size(); }
    // Whether any frame differs from the first (a collider that never moves is written once).
    bool animated() const;
};

// How a format takes the cloth's texture seams: glTF has one uv per vertex, so a seam's
// particles become a vertex per uv (Split); USD keeps the particles as its points, in the
// mesh file's order, and the uvs per face corner (PerCorner).
enum class Seams { Split, PerCorner };

class AnimatedMeshes {
public:
    AnimatedMeshes(bool withColliders, Seams seams)
        : withColliders_(withColliders), seams_(seams) {}

    // The first frame fixes each mesh's vertices and triangles. A collider whose surface
    // later has another vertex count (a sphere given more slices) keeps its last frame.
    void add(const Cloth& cloth, const std::vector<ColliderSurface>& colliders);

    // The cloth first, then the colliders in the order of the first frame.
    const std::vector<MeshAnimation>& meshes() const { return meshes_; }
    int frames() const { return frames_; }

private:
    bool withColliders_;
    Seams seams_;
    int frames_ = 0;
    TexturedSurface surface_;
    std::vector<MeshAnimation> meshes_;
};

}  // namespace weft
