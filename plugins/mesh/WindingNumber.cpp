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

double WindingNumber::at(const Vec3& point) const {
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
