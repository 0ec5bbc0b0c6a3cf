#pragma once
// The sharp features of a solid, in its own frame: the edges where its surface folds outwards
// (convex, beyond a small angle) or ends (the border of an open sheet), and the corners where
// such edges meet. Contact per particle keeps every vertex of the cloth `thickness` from the
// surface, but a cloth triangle spanning a sharp edge cuts the corner between its vertices,
// and the edge shows through; SurfaceCollider therefore also keeps the cloth's edges that far
// from these edges, and its triangles that far from these corners (SurfaceCollider.h).
//
// A shape lists its features once (SurfaceCollider::sharpFeatures()); the set keeps them in a
// bounding-volume hierarchy for the search of those near a cloth edge or triangle, long edges
// cut into pieces there so that the boxes stay tight (a table's edge is as long as the table).

#include <weft/Types.h>

#include <cstdint>
#include <vector>

namespace weft {

class SharpFeatures {
public:
    struct Edge {
        Vec3 a = Vec3::Zero(), b = Vec3::Zero();
        // Unit, out of the solid, which lies behind it near the edge (the mean of the two
        // faces' normals): the direction a cloth edge touching the edge exactly is pushed.
        Vec3 normal = Vec3::UnitY();
    };
    struct Corner {
        Vec3 point = Vec3::Zero();
        Vec3 normal = Vec3::UnitY();  // unit, out of the solid, which lies behind it
    };

    SharpFeatures() = default;
    SharpFeatures(std::vector<Edge> edges, std::vector<Corner> corners);

    const std::vector<Edge>& edges() const { return edges_; }
    const std::vector<Corner>& corners() const { return corners_; }
    bool empty() const { return edges_.empty() && corners_.empty(); }

    // Appends to `out` the indices of the edges (corners) near the box [low, high]: every one
    // with a point in it (and maybe a few more), each once, in a fixed order.
    void edgesNear(const Vec3& low, const Vec3& high, std::vector<std::uint32_t>& out) const;
    void cornersNear(const Vec3& low, const Vec3& high, std::vector<std::uint32_t>& out) const;
    // Whether an edge or a corner may have a point in the box [low, high]: false when none
    // has; much cheaper than listing them.
    bool anyNear(const Vec3& low, const Vec3& high) const;

    // A box's: its 12 edges and 8 corners, centred at the origin with these half extents.
    static SharpFeatures ofBox(const Vec3& halfExtents);

private:
    // A hierarchy of boxes, each leaf a few features.
    struct Node {
        Vec3 low, high;
        std::uint32_t first = 0;  // leaf: first entry of the order; inner: the second child
        std::uint32_t count = 0;  // features of a leaf; 0 for an inner node
    };
    struct Tree {
        // nodes[0] is the root; an inner node's first child follows it.
        std::vector<Node> nodes;
        std::vector<std::uint32_t> order;  // feature indices, leaves' ranges contiguous
        void build(const std::vector<Vec3>& lows, const std::vector<Vec3>& highs);
        void query(const Vec3& low, const Vec3& high, std::vector<std::uint32_t>& out) const;
        bool meets(const Vec3& low, const Vec3& high) const;
    };

    std::vector<Edge> edges_;
    std::vector<Corner> corners_;
    std::vector<std::uint32_t> pieceEdge_;  // the edge each piece of the edges' tree is of
    Tree edgeTree_, cornerTree_;
};

}  // namespace weft
