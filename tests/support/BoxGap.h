#pragma once
// An exact measure, independent of the colliders' code, of how close a cloth comes to solids
// made of axis-aligned boxes: the gap between a box and a triangle, the smallest distance
// between any of their points, or 0 when they meet (a part of the triangle inside the box, or
// an edge of the box through the triangle).
//
// Two disjoint convex polytopes are nearest at a vertex of one and a face of the other or at
// two edges, so the gap is the least of: the triangle's corners to the box (clamping), the
// box's corners to the triangle and the box's edges to the triangle's edges (ClosestPoints.h).
// They meet when a corner of the triangle is inside the box, an edge of the triangle passes
// through the box (slabs) or an edge of the box passes through the triangle (a barycentric
// solve).

#include <weft/ClosestPoints.h>
#include <weft/Cloth.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace weft::test {

struct AlignedBox {
    Vec3d low = Vec3d::Zero(), high = Vec3d::Zero();
};

inline std::array<Vec3d, 8> boxCorners(const AlignedBox& box) {
    std::array<Vec3d, 8> corners;
    for (int i = 0; i < 8; ++i)
        corners[i] =
            Vec3d((i & 1) ? box.high.x() : box.low.x(), (i & 2) ? box.high.y() : box.low.y(),
                  (i & 4) ? box.high.z() : box.low.z());
    return corners;
}

inline bool segmentMeetsBox(const Vec3d& from, const Vec3d& to, const AlignedBox& box) {
    double enter = 0, leave = 1;
    const Vec3d d = to - from;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) {
            if (from[a] < box.low[a] || from[a] > box.high[a]) return false;
            continue;
        }
        double t0 = (box.low[a] - from[a]) / d[a], t1 = (box.high[a] - from[a]) / d[a];
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
        if (enter > leave) return false;
    }
    return true;
}

inline bool segmentMeetsTriangle(const Vec3d& from, const Vec3d& to, const Vec3d& a, const Vec3d& b,
                                 const Vec3d& c) {
    // from + s (to - from) = a + u (b - a) + v (c - a), by Cramer's rule.
    const Vec3d d = to - from, e1 = b - a, e2 = c - a, r = from - a;
    const double det = -d.dot(e1.cross(e2));
    if (std::abs(det) < 1e-300) return false;  // parallel: the edge tests see it
    const double s = r.dot(e1.cross(e2)) / det;
    const double u = -d.dot(r.cross(e2)) / det;
    const double v = -d.dot(e1.cross(r)) / det;
    return s >= 0 && s <= 1 && u >= 0 && v >= 0 && u + v <= 1;
}

inline double boxTriangleGap(const AlignedBox& box, const Vec3d& a, const Vec3d& b,
                             const Vec3d& c) {
    const std::array<Vec3d, 3> tri{a, b, c};
    const std::array<Vec3d, 8> corners = boxCorners(box);
    double gap = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        const Vec3d& p = tri[k];
        const Vec3d clamped = p.cwiseMax(box.low).cwiseMin(box.high);
        gap = std::min(gap, (p - clamped).norm());
        if (segmentMeetsBox(p, tri[(k + 1) % 3], box)) return 0;
    }
    for (const Vec3d& corner : corners)
        gap = std::min(gap, closestOnTriangle(corner, a, b, c).distance);
    // Corners i and i | 2^axis differ along one axis: the box's 12 edges.
    for (int axis = 0; axis < 3; ++axis)
        for (int i = 0; i < 8; ++i) {
            if (i & (1 << axis)) continue;
            const Vec3d &p = corners[i], &q = corners[i | (1 << axis)];
            if (segmentMeetsTriangle(p, q, a, b, c)) return 0;
            for (int k = 0; k < 3; ++k)
                gap =
                    std::min(gap, closestBetweenSegments(tri[k], tri[(k + 1) % 3], p, q).distance);
        }
    return gap;
}

// The least gap between any of the boxes and any triangle of the cloth. A pair whose bounding
// boxes are further apart than the least gap so far cannot be nearer: it is passed over.
inline double clothGap(const Cloth& cloth, const std::vector<AlignedBox>& boxes) {
    double gap = std::numeric_limits<double>::infinity();
    for (const auto& t : cloth.triangles.v) {
        const Vec3d a = cloth.x[t[0]].cast<double>(), b = cloth.x[t[1]].cast<double>(),
                    c = cloth.x[t[2]].cast<double>();
        const Vec3d low = a.cwiseMin(b).cwiseMin(c), high = a.cwiseMax(b).cwiseMax(c);
        for (const AlignedBox& box : boxes) {
            const Vec3d apart = (box.low - high).cwiseMax(low - box.high).cwiseMax(0.0);
            if (apart.norm() >= gap) continue;
            gap = std::min(gap, boxTriangleGap(box, a, b, c));
        }
    }
    return gap;
}

// The boxes of a mesh made of axis-aligned boxes (as scenes/meshes/table.obj): the bounds of
// each group of 8 vertices in their order (the loader numbers them in the order faces use
// them, so a file that lists its boxes one after the other gives their vertices in eights).
inline std::vector<AlignedBox> boxesOfMesh(const Cloth& mesh) {
    std::vector<AlignedBox> boxes;
    for (std::size_t first = 0; first + 8 <= mesh.x.size(); first += 8) {
        AlignedBox box{mesh.x[first].cast<double>(), mesh.x[first].cast<double>()};
        for (std::size_t k = first; k < first + 8; ++k) {
            box.low = box.low.cwiseMin(mesh.x[k].cast<double>());
            box.high = box.high.cwiseMax(mesh.x[k].cast<double>());
        }
        boxes.push_back(box);
    }
    return boxes;
}

}  // namespace weft::test
