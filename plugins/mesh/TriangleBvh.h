#pragma once
// A bounding-volume hierarchy over a fixed triangle mesh, for the mesh collider's queries: the
// nearest surface point within a distance, the first triangle a segment passes through, the
// triangles near a box; its nodes are public for the winding number (WindingNumber.h), which
// keeps a summary of each. Axis-aligned boxes, split at the median of the longest axis of the
// triangles' centres, a few triangles per leaf.

#include <weft/Types.h>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace weft::mesh {

class TriangleBvh {
public:
    using Triangle = std::array<Index, 3>;

    // Which part of a triangle a nearest point lies on: inside the face, on edge k (from
    // corner k to corner k + 1), or at corner k.
    enum class Feature : std::uint8_t { Face, Edge, Corner };
    struct Nearest {
        Vec3 point;
        std::size_t triangle = 0;
        Feature feature = Feature::Face;
        int index = 0;  // the edge or corner, for Edge and Corner
        Real distance = 0;
    };
    struct Crossing {
        Vec3 point;
        std::size_t triangle = 0;
        double along = 0;  // 0 at the segment's start, 1 at its end
    };

    TriangleBvh() = default;
    TriangleBvh(std::vector<Vec3> vertices, std::vector<Triangle> triangles);

    const std::vector<Vec3>& vertices() const { return vertices_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }

    // Whether p is inside the box around the whole mesh.
    bool contains(const Vec3& p) const {
        return !nodes_.empty() && nodes_[0].box.squaredDistance(p) == 0;
    }
    // The nearest point of the surface to p, if one is closer than `within`, leaving out the
    // triangles of `skip`.
    std::optional<Nearest> nearest(const Vec3& p, Real within,
                                   std::span<const std::size_t> skip = {}) const;
    // The triangle the segment from `from` to `to` passes through first, if any; a triangle
    // is also passed through when the segment ends exactly on it.
    std::optional<Crossing> firstCrossing(const Vec3& from, const Vec3& to) const;
    // Appends to `out` the triangles whose bounding box meets the box [low, high].
    void trianglesNear(const Vec3& low, const Vec3& high, std::vector<std::uint32_t>& out) const;

    struct Box {
        Vec3 low = Vec3::Constant(std::numeric_limits<Real>::max());
        Vec3 high = Vec3::Constant(std::numeric_limits<Real>::lowest());
        void grow(const Vec3& p);
        void grow(const Box& b);
        Real squaredDistance(const Vec3& p) const;
    };
    struct Node {
        Box box;
        std::uint32_t first = 0;  // leaf: first entry of order_; inner: the second child
        std::uint32_t count = 0;  // triangles of a leaf; 0 for an inner node
    };
    const std::vector<Node>& nodes() const { return nodes_; }
    // Triangle indices: a leaf holds order()[first, first + count).
    const std::vector<std::uint32_t>& order() const { return order_; }

private:
    std::uint32_t build(std::uint32_t begin, std::uint32_t end, const std::vector<Vec3>& centres);

    std::vector<Vec3> vertices_;
    std::vector<Triangle> triangles_;
    std::vector<std::uint32_t> order_;  // triangle indices, leaves' ranges contiguous
    std::vector<Node> nodes_;  // nodes_[0] is the root; an inner node's first child follows it
};

}  // namespace weft::mesh
