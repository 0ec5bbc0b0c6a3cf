#pragma once
// What the viewport draws: a copy of the cloth taken between two steps, so that rendering
// never reads arrays that the simulation thread is writing.

#include <weft/Overlay.h>
#include <weft/RenderMesh.h>
#include <weft/TexturedSurface.h>
#include <weft/Types.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace weft::editor {

struct ClothFrame {
    std::vector<Vec3> positions;
    std::vector<Vec2> uv;
    std::vector<std::uint8_t> pinned;  // 1 where invMass is 0
    std::vector<std::array<Index, 3>> triangles;
    // Where a texture seam gives particles several uvs (TexturedSurface.h): the surface as
    // drawn, one vertex per particle and uv. Empty without seams: the particles are drawn.
    TexturedSurface seamSurface;
    std::vector<std::array<Index, 2>> springs;
    std::vector<Real> springStrain;  // (l - L0) / L0, per spring
    // What the enabled components draw through their roles (SceneDrawing): the Drawable
    // ones' surfaces, the Overlay ones' lines, arrows and points.
    std::vector<std::shared_ptr<const RenderMesh>> surfaces;
    OverlayShapes overlay;
    // Changes whenever triangles or springs change (tearing, a new cloth): renderers
    // re-upload index buffers only then.
    std::uint64_t topologyVersion = 0;
    double time = 0;
    std::int64_t steps = 0;

    bool empty() const { return positions.empty(); }
};

// Per-vertex strain for the heat map: the largest |strain| of the structural springs at
// each vertex (0 where none).
std::vector<Real> vertexStrain(const ClothFrame& frame, std::size_t vertexCount);

}  // namespace weft::editor
