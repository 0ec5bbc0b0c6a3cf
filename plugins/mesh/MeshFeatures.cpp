#include "MeshFeatures.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace weft::mesh {

namespace {

// How far off the surface, as a fraction of the mesh's size, a point is taken to be just
// outside it (to tell whether a feature is buried).
constexpr Real kOff = 1e-5f;
// A sum of unit normals shorter than this cancelled out.
constexpr Real kCancelled = 1e-6f;

struct Use {
    std::uint32_t triangle = 0;
    int edge = 0;  // from corner edge to corner edge + 1
};

}  // namespace

SharpFeatures meshFeatures(const TriangleBvh& bvh, const PseudoNormals& normals, bool closed,
                           const std::function<bool(const Vec3&)>& inside) {
    const auto& vertices = bvh.vertices();
    const auto& triangles = bvh.triangles();
    if (vertices.empty()) return {};
    Vec3 low = vertices[0], high = vertices[0];
    for (const Vec3& v : vertices) {
        low = low.cwiseMin(v);
        high = high.cwiseMax(v);
    }
    const Real off = kOff * (high - low).norm();
    const auto buried = [&](const Vec3& p, const Vec3& n) { return inside && inside(p + off * n); };

    // Each edge's uses by the faces that are not buried, in a fixed order.
    std::map<std::pair<Index, Index>, std::vector<Use>> uses;
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
        const auto& tri = triangles[t];
        const Vec3& n = normals.face(t);
        if (n.isZero()) continue;
        const Vec3 centre = (vertices[tri[0]] + vertices[tri[1]] + vertices[tri[2]]) / Real(3);
        if (buried(centre, n)) continue;
        for (int k = 0; k < 3; ++k) {
            const Index i = tri[k], j = tri[(k + 1) % 3];
            uses[{std::min(i, j), std::max(i, j)}].push_back({t, k});
        }
    }

    const Real flat = Real(std::cos(kSharpDegrees * std::numbers::pi / 180));
    const auto third = [&](const Use& use) {
        return vertices[triangles[use.triangle][(use.edge + 2) % 3]];
    };
    const auto forwards = [&](const Use& use, Index from) {
        return triangles[use.triangle][use.edge] == from;
    };
    std::vector<SharpFeatures::Edge> edges;
    std::map<Index, Vec3> cornerSums;
    for (const auto& [key, list] : uses) {
        const Vec3 &a = vertices[key.first], &b = vertices[key.second];
        const Vec3 n1 = normals.face(list[0].triangle);
        // Out of the face, in its plane, across the edge: the normal of a border.
        Vec3 across = (b - a).cross(n1);
        if ((third(list[0]) - a).dot(across) > 0) across = -across;
        across.normalize();
        Vec3 normal;
        if (list.size() == 1) {
            if (closed) continue;  // the rest of the edge is buried
            normal = across;
        } else if (list.size() == 2) {
            Vec3 n2 = normals.face(list[1].triangle);
            // A sheet's faces need not be wound the same way round; a solid's are.
            if (forwards(list[0], key.first) == forwards(list[1], key.first)) n2 = -n2;
            if (n1.dot(n2) > flat) continue;
            // Convex seen from the side n1 points to: the other face falls away behind it.
            const bool convex = (third(list[1]) - a).dot(n1) < 0;
            if (closed && !convex) continue;
            const Vec3 sum = convex ? Vec3(n1 + n2) : Vec3(-(n1 + n2));
            normal = sum.norm() > kCancelled ? Vec3(sum.normalized()) : across;
        } else {
            continue;  // more than two faces: no one outside to push towards
        }
        if (buried((a + b) / Real(2), normal)) continue;
        edges.push_back({a, b, normal});
        for (const Index v : {key.first, key.second})
            cornerSums.try_emplace(v, Vec3::Zero()).first->second += normal;
    }
    std::vector<SharpFeatures::Corner> corners;
    for (const auto& [v, sum] : cornerSums) {
        if (!(sum.norm() > kCancelled)) continue;
        const Vec3 normal = sum.normalized();
        if (buried(vertices[v], normal)) continue;
        corners.push_back({vertices[v], normal});
    }
    return SharpFeatures(std::move(edges), std::move(corners));
}

}  // namespace weft::mesh
