#pragma once
// Independent checks of a Drawable's render mesh against the solid it draws: every vertex on
// the collider's surface (its signed distance zero), normals pointing out of the solid,
// triangles wound counter-clockwise seen from outside, and the surface's area.

#include <weft/Collider.h>
#include <weft/RenderMesh.h>

#include <QtTest>
#include <cmath>

namespace weft::test {

inline Vec3 triangleCross(const RenderMesh& mesh, const std::array<std::uint32_t, 3>& t) {
    const Vec3& a = mesh.positions[t[0]];
    return (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
}

inline double renderMeshArea(const RenderMesh& mesh) {
    double area = 0;
    for (const auto& t : mesh.triangles) area += 0.5 * double(triangleCross(mesh, t).norm());
    return area;
}

// QVERIFY-style: true when the mesh draws the collider's surface, to `tolerance` metres.
inline bool drawsSurfaceOf(const RenderMesh& mesh, const Collider& collider, Real tolerance) {
    if (mesh.empty() || mesh.normals.size() != mesh.positions.size()) return false;
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
        const Vec3& p = mesh.positions[k];
        const Vec3& n = mesh.normals[k];
        if (std::abs(collider.signedDistance(p)) > tolerance) return false;
        if (std::abs(n.norm() - 1) > 1e-4f) return false;
        // Outward: a step along the normal leaves the solid, a step against it enters.
        const Real step = 1e-2f;
        if (!(collider.signedDistance(p + step * n) > collider.signedDistance(p - step * n)))
            return false;
    }
    for (const auto& t : mesh.triangles) {
        for (std::uint32_t v : t)
            if (v >= mesh.positions.size()) return false;
        // Counter-clockwise seen from outside: the winding's normal agrees with the vertices'.
        const Vec3 n = mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]];
        const Vec3 w = triangleCross(mesh, t);
        if (w.norm() > 0 && !(w.dot(n) > 0)) return false;
    }
    return true;
}

}  // namespace weft::test
