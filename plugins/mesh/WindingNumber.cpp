#include "WindingNumber.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace weft::mesh {

namespace {

// A node counts as one dipole from further than this many times its radius: its first-order
// term is then within a few per cent of its triangles' exact sum, far from what separates a
// winding number of 0 from one of 1.
constexpr double kFar = 3;
// A ray that passes this near an edge of a face (in barycentric terms), or a face's plane
// that it runs along this nearly, grazes it: the count along it means nothing.
constexpr double kGraze = 1e-9;

}  // namespace

WindingNumber::WindingNumber(const TriangleBvh& bvh) : bvh_(&bvh) {
    const auto& nodes = bvh.nodes();
    const auto& vertices = bvh.vertices();
    const auto& triangles = bvh.triangles();
    summaries_.assign(nodes.size(), Summary{});
    std::vector<double> areas(nodes.size(), 0);
    // Children come after their parent: from the last node back, each node's children are done.
    for (std::size_t i = nodes.size(); i-- > 0;) {
        const TriangleBvh::Node& node = nodes[i];
        Summary& summary = summaries_[i];
        Vec3d weighted = Vec3d::Zero();
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                const auto& t = triangles[bvh.order()[k]];
                const Vec3d a = vertices[t[0]].cast<double>(), b = vertices[t[1]].cast<double>(),
                            c = vertices[t[2]].cast<double>();
                const Vec3d areaNormal = (b - a).cross(c - a) / 2;
                const double area = areaNormal.norm();
                summary.areaNormal += areaNormal;
                weighted += area * (a + b + c) / 3;
                areas[i] += area;
            }
        } else {
            for (const std::size_t child : {i + 1, std::size_t(node.first)}) {
                summary.areaNormal += summaries_[child].areaNormal;
                weighted += areas[child] * summaries_[child].centre;
                areas[i] += areas[child];
            }
        }
        summary.centre = areas[i] > 0 ? Vec3d(weighted / areas[i])
                                      : Vec3d((node.box.low + node.box.high).cast<double>() / 2);
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
                for (Index v : triangles[bvh.order()[k]])
                    summary.radius = std::max(summary.radius,
                                              (vertices[v].cast<double>() - summary.centre).norm());
        } else {
            for (const std::size_t child : {i + 1, std::size_t(node.first)})
                summary.radius =
                    std::max(summary.radius, (summaries_[child].centre - summary.centre).norm() +
                                                 summaries_[child].radius);
        }
    }
}

double WindingNumber::triangleAngle(std::size_t triangle, const Vec3d& p) const {
    const auto& t = bvh_->triangles()[triangle];
    const auto& vertices = bvh_->vertices();
    const Vec3d a = vertices[t[0]].cast<double>() - p, b = vertices[t[1]].cast<double>() - p,
                c = vertices[t[2]].cast<double>() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    return 2 * std::atan2(det, den);
}

std::optional<int> WindingNumber::alongRay(const Vec3d& p) const {
    const auto& nodes = bvh_->nodes();
    const auto& vertices = bvh_->vertices();
    const auto& triangles = bvh_->triangles();
    // A direction along no axis, face diagonal or other simple ratio: a mesh built on a grid
    // (a table, a box) and a point on one of its planes of symmetry (a cloth's middle) do not
    // put the ray through an edge.
    static const Vec3d direction = Vec3d(0.431, 0.877, 0.213).normalized();
    const TriangleBvh::Box& root = nodes[0].box;
    const Vec3d low = root.low.cast<double>(), high = root.high.cast<double>();
    // Long enough to leave the mesh's box from anywhere inside it.
    const double length = 2 * (high - low).norm() + 1;
    const Vec3d inverse = direction.cwiseInverse();
    int count = 0;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const TriangleBvh::Node& node = nodes[index];
        // Slabs: the ray's parameter range inside the node's box.
        const Vec3d t0 = (node.box.low.cast<double>() - p).cwiseProduct(inverse);
        const Vec3d t1 = (node.box.high.cast<double>() - p).cwiseProduct(inverse);
        const double enter = std::max(t0.cwiseMin(t1).maxCoeff(), 0.0);
        const double leave = std::min(t0.cwiseMax(t1).minCoeff(), length);
        if (enter > leave) continue;
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                const auto& t = triangles[bvh_->order()[k]];
                const Vec3d a = vertices[t[0]].cast<double>();
                const Vec3d e1 = vertices[t[1]].cast<double>() - a;
                const Vec3d e2 = vertices[t[2]].cast<double>() - a;
                const Vec3d q = direction.cross(e2);
                const double det = e1.dot(q);
                const double scale = e1.norm() * e2.norm();
                const Vec3d r = p - a;
                if (!(std::abs(det) > kGraze * scale)) {
                    // Along the face's plane: a graze if the ray is in it.
                    if (std::abs(r.dot(e1.cross(e2))) <= kGraze * scale * (r.norm() + 1e-300))
                        return std::nullopt;
                    continue;
                }
                const double u = r.dot(q) / det;
                const Vec3d w = r.cross(e1);
                const double v = direction.dot(w) / det;
                const double s = e2.dot(w) / det;
                const double margin = kGraze;
                if (u < -margin || v < -margin || u + v > 1 + margin || s < -margin) continue;
                // Near an edge or a corner of the face, or starting on it: no count.
                if (u < margin || v < margin || u + v > 1 - margin || s < margin * length)
                    return std::nullopt;
                count += det < 0 ? 1 : -1;  // det < 0: the ray goes along the face's normal
            }
            continue;
        }
        if (top + 2 > 64) continue;
        stack[top++] = node.first;
        stack[top++] = index + 1;
    }
    return count;
}

double WindingNumber::at(const Vec3& point) const {
    if (!bvh_ || summaries_.empty()) return 0;
    if (const std::optional<int> count = alongRay(point.cast<double>())) return *count;
    return generalized(point);
}

double WindingNumber::generalized(const Vec3& point) const {
    if (!bvh_ || summaries_.empty()) return 0;
    const Vec3d p = point.cast<double>();
    const auto& nodes = bvh_->nodes();
    double angle = 0;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Summary& summary = summaries_[index];
        const Vec3d towards = summary.centre - p;
        const double distance = towards.norm();
        if (distance > kFar * summary.radius) {
            angle += summary.areaNormal.dot(towards) / (distance * distance * distance);
            continue;
        }
        const TriangleBvh::Node& node = nodes[index];
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
                angle += triangleAngle(bvh_->order()[k], p);
            continue;
        }
        if (top + 2 > 64) continue;
        stack[top++] = node.first;
        stack[top++] = index + 1;
    }
    return angle / (4 * std::numbers::pi);
}

}  // namespace weft::mesh
