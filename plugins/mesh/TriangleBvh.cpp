#include "TriangleBvh.h"

#include <weft/ClosestPoints.h>

#include <algorithm>
#include <cmath>

namespace weft::mesh {

namespace {

constexpr std::uint32_t kLeafSize = 4;

using Nearest = TriangleBvh::Nearest;
using Feature = TriangleBvh::Feature;

// The point of triangle abc nearest to p, and the feature it lies on: a corner when one
// weight is all of it, an edge (from corner k to k + 1) when one weight is 0, else the face.
Nearest nearestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const PointTriangleClosest closest =
        closestOnTriangle(p.cast<double>(), a.cast<double>(), b.cast<double>(), c.cast<double>());
    const double* w = closest.weight;
    Nearest out;
    out.point =
        (w[0] * a.cast<double>() + w[1] * b.cast<double>() + w[2] * c.cast<double>()).cast<Real>();
    out.distance = Real(closest.distance);
    for (int k = 0; k < 3; ++k) {
        if (w[k] == 1) {
            out.feature = Feature::Corner;
            out.index = k;
            return out;
        }
        // The weight opposite edge k (corners k and k + 1) is that of corner k + 2.
        if (w[(k + 2) % 3] == 0) {
            out.feature = Feature::Edge;
            out.index = k;
        }
    }
    return out;
}

// Where the segment from + s (to - from), s in [0, 1], meets triangle abc, computed in double
// (Möller and Trumbore's barycentric solve); a segment in the triangle's plane meets nothing.
std::optional<double> segmentMeetsTriangle(const Eigen::Vector3d& from,
                                           const Eigen::Vector3d& along, const Vec3& a,
                                           const Vec3& b, const Vec3& c) {
    const Eigen::Vector3d a0 = a.cast<double>();
    const Eigen::Vector3d e1 = b.cast<double>() - a0, e2 = c.cast<double>() - a0;
    const Eigen::Vector3d q = along.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-300) return std::nullopt;
    const double inv = 1 / det;
    const Eigen::Vector3d t = from - a0;
    const double u = t.dot(q) * inv;
    if (u < 0 || u > 1) return std::nullopt;
    const Eigen::Vector3d r = t.cross(e1);
    const double v = along.dot(r) * inv;
    if (v < 0 || u + v > 1) return std::nullopt;
    const double s = e2.dot(r) * inv;
    if (s < 0 || s > 1) return std::nullopt;
    return s;
}

// Whether the segment from + s d, s in [0, 1], meets the box (slabs).
bool segmentMeetsBox(const Vec3& from, const Vec3& d, const Vec3& low, const Vec3& high) {
    Real enter = 0, leave = 1;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) {
            if (from[a] < low[a] || from[a] > high[a]) return false;
            continue;
        }
        const Real inv = Real(1) / d[a];
        Real t0 = (low[a] - from[a]) * inv, t1 = (high[a] - from[a]) * inv;
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
        if (enter > leave) return false;
    }
    return true;
}

}  // namespace

void TriangleBvh::Box::grow(const Vec3& p) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
}

void TriangleBvh::Box::grow(const Box& b) {
    low = low.cwiseMin(b.low);
    high = high.cwiseMax(b.high);
}

Real TriangleBvh::Box::squaredDistance(const Vec3& p) const {
    return (low - p).cwiseMax(p - high).cwiseMax(Real(0)).squaredNorm();
}

TriangleBvh::TriangleBvh(std::vector<Vec3> vertices, std::vector<Triangle> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
    if (triangles_.empty()) return;
    std::vector<Vec3> centres(triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        const Triangle& tri = triangles_[t];
        centres[t] = (vertices_[tri[0]] + vertices_[tri[1]] + vertices_[tri[2]]) / Real(3);
    }
    order_.resize(triangles_.size());
    for (std::uint32_t t = 0; t < order_.size(); ++t) order_[t] = t;
    nodes_.reserve(2 * triangles_.size() / kLeafSize + 1);
    build(0, std::uint32_t(order_.size()), centres);
}

std::uint32_t TriangleBvh::build(std::uint32_t begin, std::uint32_t end,
                                 const std::vector<Vec3>& centres) {
    const std::uint32_t index = std::uint32_t(nodes_.size());
    nodes_.emplace_back();
    Box box, spread;
    for (std::uint32_t k = begin; k < end; ++k) {
        const Triangle& tri = triangles_[order_[k]];
        for (Index v : tri) box.grow(vertices_[v]);
        spread.grow(centres[order_[k]]);
    }
    nodes_[index].box = box;
    if (end - begin <= kLeafSize) {
        nodes_[index].first = begin;
        nodes_[index].count = end - begin;
        return index;
    }
    int axis = 0;
    const Vec3 extent = spread.high - spread.low;
    if (extent.y() > extent[axis]) axis = 1;
    if (extent.z() > extent[axis]) axis = 2;
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                         return centres[a][axis] < centres[b][axis];
                     });
    build(begin, middle, centres);
    nodes_[index].first = build(middle, end, centres);
    return index;
}

std::optional<TriangleBvh::Nearest> TriangleBvh::nearest(const Vec3& p, Real within,
                                                         std::span<const std::size_t> skip) const {
    if (nodes_.empty()) return std::nullopt;
    std::optional<Nearest> best;
    Real bestSquared = within * within;
    if (!std::isfinite(bestSquared)) bestSquared = std::numeric_limits<Real>::max();
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (node.box.squaredDistance(p) >= bestSquared) continue;
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                if (std::find(skip.begin(), skip.end(), std::size_t(order_[k])) != skip.end())
                    continue;
                const Triangle& tri = triangles_[order_[k]];
                Nearest candidate =
                    nearestOnTriangle(p, vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]);
                const Real squared = (candidate.point - p).squaredNorm();
                if (squared >= bestSquared) continue;
                bestSquared = squared;
                candidate.triangle = order_[k];
                candidate.distance = std::sqrt(squared);
                best = candidate;
            }
            continue;
        }
        // The nearer child last, so that it is searched first and prunes the other.
        const std::uint32_t left = std::uint32_t(&node - nodes_.data()) + 1, right = node.first;
        const bool leftNearer =
            nodes_[left].box.squaredDistance(p) <= nodes_[right].box.squaredDistance(p);
        if (top + 2 > 64) continue;  // deeper than any median-split tree of 2^32 triangles
        stack[top++] = leftNearer ? right : left;
        stack[top++] = leftNearer ? left : right;
    }
    return best;
}

std::optional<TriangleBvh::Crossing> TriangleBvh::firstCrossing(const Vec3& from,
                                                                const Vec3& to) const {
    if (nodes_.empty()) return std::nullopt;
    const Vec3 d = to - from;
    const Eigen::Vector3d start = from.cast<double>(), along = d.cast<double>();
    std::optional<Crossing> first;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = nodes_[index];
        if (!segmentMeetsBox(from, d, node.box.low, node.box.high)) continue;
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                const Triangle& tri = triangles_[order_[k]];
                const std::optional<double> s =
                    segmentMeetsTriangle(start, along, vertices_[tri[0]], vertices_[tri[1]],
                                         vertices_[tri[2]]);
                if (!s || (first && *s >= first->along)) continue;
                first = Crossing{(start + *s * along).cast<Real>(), order_[k], *s};
            }
            continue;
        }
        if (top + 2 > 64) continue;
        stack[top++] = node.first;
        stack[top++] = index + 1;
    }
    return first;
}

void TriangleBvh::trianglesNear(const Vec3& low, const Vec3& high,
                                std::vector<std::uint32_t>& out) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = nodes_[index];
        if ((node.box.low.array() > high.array()).any() ||
            (low.array() > node.box.high.array()).any())
            continue;
        if (node.count > 0) {
            out.insert(out.end(), order_.begin() + node.first,
                       order_.begin() + node.first + node.count);
            continue;
        }
        if (top + 2 > 64) continue;
        stack[top++] = node.first;
        stack[top++] = index + 1;
    }
}

}  // namespace weft::mesh
