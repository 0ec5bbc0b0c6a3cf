#pragma once
// A surface as a front end draws it: triangles in world space with a normal per vertex. What
// a Drawable component (a collider) hands the editor, which needs no code of its own for
// any shape.

#include <weft/Types.h>

#include <array>
#include <cstdint>
#include <vector>

namespace weft {

struct RenderMesh {
    // Solid: a closed or open surface seen from outside. Ground: an unbounded plane, drawn
    // from both sides with a grid that fades into the background with distance.
    enum class Surface { Solid, Ground };

    Surface surface = Surface::Solid;
    std::vector<Vec3> positions;                          // m, world space
    std::vector<Vec3> normals;                            // unit, one per position
    std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside

    bool empty() const { return triangles.empty(); }
    // Appends a vertex and returns its index.
    std::uint32_t addVertex(const Vec3& position, const Vec3& normal);
};

// The shapes of the standard colliders, for their renderMesh().
// A sphere of `slices` around its axis and `stacks` from pole to pole.
RenderMesh sphereRenderMesh(const Vec3& centre, Real radius, int slices = 48, int stacks = 24);
// A box with these half extents along its local axes, turned by `rotation` (a rotation
// matrix) and centred at `centre`; four vertices per face, so that each face keeps its normal.
RenderMesh boxRenderMesh(const Vec3& centre, const Vec3& halfExtents,
                         const Mat3& rotation = Mat3::Identity());
// A square of side 2 halfSize on the plane through `point` with normal `normal`, centred on
// `point`: a plane drawn as ground (Surface::Ground).
RenderMesh planeRenderMesh(const Vec3& point, const Vec3& normal, Real halfSize);

}  // namespace weft
