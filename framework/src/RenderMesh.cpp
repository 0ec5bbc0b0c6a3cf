#include <weft/RenderMesh.h>

#include <array>
#include <cmath>
#include <utility>

namespace weft {

namespace {

constexpr Real kPi = Real(3.14159265358979323846);

// Counter-clockwise around a unit square.
constexpr std::array<std::pair<Real, Real>, 4> kSquareCorners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};

// Any unit vector perpendicular to the unit vector n.
Vec3 perpendicular(const Vec3& n) {
    const Vec3 other = std::abs(n.x()) < Real(0.9) ? Vec3::UnitX() : Vec3::UnitY();
    return n.cross(other).normalized();
}

}  // namespace

std::uint32_t RenderMesh::addVertex(const Vec3& position, const Vec3& normal) {
    positions.push_back(position);
    normals.push_back(normal);
    return static_cast<std::uint32_t>(positions.size() - 1);
}

RenderMesh sphereRenderMesh(const Vec3& centre, Real radius, int slices, int stacks) {
    RenderMesh mesh;
    for (int i = 0; i <= stacks; ++i) {
        const Real theta = kPi * Real(i) / Real(stacks);
        // Exactly at the poles: sin(pi) in float is not 0, and would turn the last ring of
        // triangles inside out.
        const bool pole = i == 0 || i == stacks;
        const Real ring = pole ? Real(0) : std::sin(theta);
        const Real height = i == 0 ? Real(1) : i == stacks ? Real(-1) : std::cos(theta);
        for (int j = 0; j <= slices; ++j) {
            const Real phi = 2 * kPi * Real(j) / Real(slices);
            const Vec3 n(ring * std::cos(phi), height, ring * std::sin(phi));
            mesh.addVertex(centre + radius * n, n);
        }
    }
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const auto a = static_cast<std::uint32_t>(i * (slices + 1) + j);
            const auto b = a + static_cast<std::uint32_t>(slices) + 1;
            // Going down a stack (b) and round a slice (a + 1) is counter-clockwise seen
            // from outside. At the poles one of the two has no area: left out.
            if (i > 0) mesh.triangles.push_back({a, a + 1, b});
            if (i + 1 < stacks) mesh.triangles.push_back({a + 1, b + 1, b});
        }
    }
    return mesh;
}

RenderMesh boxRenderMesh(const Vec3& centre, const Vec3& halfExtents, const Mat3& rotation) {
    RenderMesh mesh;
    for (int axis = 0; axis < 3; ++axis) {
        for (Real sign : {Real(-1), Real(1)}) {
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            const Vec3 normal = rotation.col(axis) * sign;
            const Vec3 faceCentre = centre + normal * halfExtents[axis];
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            // (u, w, axis) is right-handed, so the square runs counter-clockwise seen from
            // +axis; the face at -axis is walked the other way round.
            for (const auto& [a, b] : kSquareCorners) {
                const Real bs = sign * b;
                mesh.addVertex(faceCentre + rotation.col(u) * (a * halfExtents[u]) +
                                   rotation.col(w) * (bs * halfExtents[w]),
                               normal);
            }
            mesh.triangles.push_back({base, base + 1, base + 2});
            mesh.triangles.push_back({base, base + 2, base + 3});
        }
    }
    return mesh;
}

RenderMesh planeRenderMesh(const Vec3& point, const Vec3& normal, Real halfSize) {
    RenderMesh mesh;
    mesh.surface = RenderMesh::Surface::Ground;
    const Vec3 n = normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3(Vec3::UnitY());
    const Vec3 u = perpendicular(n), v = n.cross(u);
    // (u, v, n) is right-handed: the square runs counter-clockwise seen from the normal's side.
    for (const auto& [a, b] : kSquareCorners) mesh.addVertex(point + halfSize * (a * u + b * v), n);
    mesh.triangles.push_back({0, 1, 2});
    mesh.triangles.push_back({0, 2, 3});
    return mesh;
}

}  // namespace weft
