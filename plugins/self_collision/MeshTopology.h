#pragma once
// The collision primitives of the cloth's surface: its triangles, the edges of those
// triangles (each once) and the vertices that belong to at least one triangle.
//
// Tearing removes triangles between steps (TriangleArrays::remove swaps the last triangle
// into the hole), so the primitives are derived again whenever the triangles change. A
// fingerprint of the triangle array (its size and a hash of its indices) detects that
// cheaply at each call; two pairs are adjacent, and never tested, when they share a vertex
// of this mesh.

#include <weft/Cloth.h>

#include <array>
#include <cstdint>
#include <vector>

namespace weft::self_collision {

using Edge = std::array<Index, 2>;
using Triangle = std::array<Index, 3>;

class MeshTopology {
public:
    // Derives the primitives again if the cloth's triangles or particle count differ from
    // those they were derived from; returns whether it did. Without `compareIndices`, only
    // the counts are compared.
    bool update(const Cloth& cloth, bool compareIndices = true);
    // Forgets the cloth, so that the next update() derives everything.
    void clear();

    const std::vector<Triangle>& triangles() const { return triangles_; }
    const std::vector<Edge>& edges() const { return edges_; }
    const std::vector<Index>& vertices() const { return vertices_; }

private:
    static std::uint64_t fingerprint(const TriangleArrays& triangles);

    bool derived_ = false;
    std::size_t particles_ = 0;
    std::size_t triangleCount_ = 0;
    std::uint64_t fingerprint_ = 0;
    std::vector<Triangle> triangles_;
    std::vector<Edge> edges_;
    std::vector<Index> vertices_;
};

inline bool sharesVertex(const Edge& e, const Edge& f) {
    return e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1];
}

inline bool hasVertex(const Triangle& t, Index p) { return t[0] == p || t[1] == p || t[2] == p; }

}  // namespace weft::self_collision
