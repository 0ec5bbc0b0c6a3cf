#include "OverlappingParts.h"

#include <weft/TriangleIntersections.h>

#include <cmath>
#include <numeric>

namespace weft::mesh {

namespace {

// How far off a face, in units of the face's size, a point is taken to be on its outer side.
constexpr Real kOffFace = 1e-3f;

Index root(std::vector<Index>& parent, Index v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
}

bool shareCorner(const TriangleBvh::Triangle& a, const TriangleBvh::Triangle& b) {
    for (Index u : a)
        for (Index v : b)
            if (u == v) return true;
    return false;
}

}  // namespace

bool pseudoNormalsTellInside(const TriangleBvh& bvh, const PseudoNormals& normals,
                             const WindingNumber& winding, bool manifold) {
    if (!manifold) return false;
    const auto& vertices = bvh.vertices();
    const auto& triangles = bvh.triangles();
    std::vector<std::uint32_t> near;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto& a = triangles[t];
        const Vec3 low = vertices[a[0]].cwiseMin(vertices[a[1]]).cwiseMin(vertices[a[2]]);
        const Vec3 high = vertices[a[0]].cwiseMax(vertices[a[1]]).cwiseMax(vertices[a[2]]);
        near.clear();
        bvh.trianglesNear(low, high, near);
        for (std::uint32_t u : near) {
            if (u <= t) continue;
            const auto& b = triangles[u];
            if (shareCorner(a, b)) continue;
            if (trianglesIntersect(vertices[a[0]], vertices[a[1]], vertices[a[2]], vertices[b[0]],
                                   vertices[b[1]], vertices[b[2]]))
                return false;
        }
    }
    // Parts that do not meet: one inside another makes a winding number of 2 there, or a
    // cavity of 0 within 1; either way a point just outside one of its faces is not outside
    // the whole when the part is nested the same way round as the one around it.
    std::vector<Index> parent(vertices.size());
    std::iota(parent.begin(), parent.end(), Index(0));
    for (const auto& t : triangles) {
        parent[root(parent, t[1])] = root(parent, t[0]);
        parent[root(parent, t[2])] = root(parent, t[0]);
    }
    std::vector<char> checked(vertices.size(), 0);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Vec3& n = normals.face(t);
        if (n.isZero()) continue;
        const Index part = root(parent, triangles[t][0]);
        if (checked[part]) continue;
        checked[part] = 1;
        const auto& tri = triangles[t];
        const Vec3 &a = vertices[tri[0]], &b = vertices[tri[1]], &c = vertices[tri[2]];
        const Real size = std::sqrt((b - a).cross(c - a).norm());
        if (winding.inside((a + b + c) / Real(3) + kOffFace * size * n)) return false;
    }
    return true;
}

}  // namespace weft::mesh
