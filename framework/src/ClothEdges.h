#pragma once
// The cloth's surface as collision primitives: its triangles (those with three distinct
// vertices) and their edges, each once, in a fixed order. Tearing removes triangles between
// steps (TriangleArrays::remove), so update() derives them again whenever the triangle array
// changed: its size or a hash of its indices.

#include <weft/Cloth.h>

#include <array>
#include <cstdint>
#include <vector>

namespace weft {

class ClothEdges {
public:
    using Edge = std::array<Index, 2>;
    using Triangle = std::array<Index, 3>;

    // Derives the primitives again if the cloth's triangles differ from those they were
    // derived from.
    void update(const Cloth& cloth);

    const std::vector<Triangle>& triangles() const { return triangles_; }
    // Sorted, smaller index first.
    const std::vector<Edge>& edges() const { return edges_; }

private:
    bool derived_ = false;
    std::size_t particles_ = 0;
    std::size_t count_ = 0;
    std::uint64_t hash_ = 0;
    std::vector<Triangle> triangles_;
    std::vector<Edge> edges_;
};

}  // namespace weft
