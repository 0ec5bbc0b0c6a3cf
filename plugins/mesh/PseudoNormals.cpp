#include "PseudoNormals.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace weft::mesh {

namespace {

// A sum of normals shorter than this cancelled out: it has no direction.
constexpr Real kCancelled = 1e-6f;

Real angleAt(const Vec3& corner, const Vec3& a, const Vec3& b) {
    const Vec3 u = (a - corner).normalized(), v = (b - corner).normalized();
    return std::acos(std::clamp(u.dot(v), Real(-1), Real(1)));
}

// The sum's direction, or zero when it has none.
Vec3 direction(const Vec3& sum) {
    const Real length = sum.norm();
    return length > kCancelled ? Vec3(sum / length) : Vec3(Vec3::Zero());
}

}  // namespace

PseudoNormals::PseudoNormals(const std::vector<Vec3>& vertices,
                             const std::vector<TriangleBvh::Triangle>& triangles) {
    faces_.resize(triangles.size());
    corners_.assign(vertices.size(), Vec3::Zero());
    std::map<std::pair<Index, Index>, Vec3> edgeSums;
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        const auto& t = triangles[f];
        const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
        const Vec3 area = (b - a).cross(c - a);
        faces_[f] = area.norm() > 0 ? Vec3(area.normalized()) : Vec3(Vec3::Zero());
        if (faces_[f].isZero()) continue;  // no area: no direction, and no angles
        corners_[t[0]] += angleAt(a, b, c) * faces_[f];
        corners_[t[1]] += angleAt(b, c, a) * faces_[f];
        corners_[t[2]] += angleAt(c, a, b) * faces_[f];
        for (int k = 0; k < 3; ++k) {
            const Index i = t[k], j = t[(k + 1) % 3];
            // Inserted as zero: an Eigen vector left to its default constructor is not.
            edgeSums.try_emplace({std::min(i, j), std::max(i, j)}, Vec3::Zero()).first->second +=
                faces_[f];
        }
    }
    for (Vec3& n : corners_) n = direction(n);
    edges_.resize(triangles.size());
    for (std::size_t f = 0; f < triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const Index i = triangles[f][k], j = triangles[f][(k + 1) % 3];
            const auto sum = edgeSums.find({std::min(i, j), std::max(i, j)});
            edges_[f][k] = sum == edgeSums.end() ? Vec3(Vec3::Zero()) : direction(sum->second);
        }
}

Vec3 PseudoNormals::at(const TriangleBvh::Nearest& nearest,
                       const std::vector<TriangleBvh::Triangle>& triangles) const {
    Vec3 n = faces_[nearest.triangle];
    switch (nearest.feature) {
    case TriangleBvh::Feature::Corner:
        n = corners_[triangles[nearest.triangle][nearest.index]];
        break;
    case TriangleBvh::Feature::Edge: n = edges_[nearest.triangle][nearest.index]; break;
    case TriangleBvh::Feature::Face: break;
    }
    return n.isZero() ? faces_[nearest.triangle] : n;
}

}  // namespace weft::mesh
