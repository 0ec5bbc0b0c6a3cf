// Springs of an arbitrary triangle mesh.
//
// Every edge is a structural spring. Across every interior edge (a, b) shared by two
// triangles (a, b, c) and (b, a, d), the spring (c, d) resists folding. When (a, b) is the
// longest edge of both triangles, the two triangles are the halves of a quad and (a, b) its
// diagonal, so (c, d) is the quad's other diagonal: a shear spring, exactly as on a grid.
// Otherwise (c, d) spans two cells and works as a bend spring.
//
// A pair's class is a property of the mesh, decided before the spec's enabled flags are
// applied: disabling structural springs never turns an edge into a bend spring.

#include <weft/ClothBuilder.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace weft {

namespace {

std::uint64_t pairKey(Index a, Index b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

struct Edge {
    Index a, b;              // a < b
    int triangles = 0;       // how many triangles use it
    Index opposite[2]{};     // the vertex opposite the edge in the first two triangles
    std::size_t owner[2]{};  // those triangles
};

bool generates(const SpringClassSpec& springClass) {
    return springClass.enabled && springClass.stiffness > 0;
}

// True when edge (a, b) is strictly the longest of triangle t. Ties count as not longest (with
// a relative margin for rounding): the shared edge of two equilateral triangles is no diagonal.
bool isLongestEdge(const Cloth& cloth, const std::array<Index, 3>& t, Index a, Index b) {
    const Real edge = (cloth.x[b] - cloth.x[a]).squaredNorm();
    for (int k = 0; k < 3; ++k) {
        const Index p = t[k], q = t[(k + 1) % 3];
        if ((p == a && q == b) || (p == b && q == a)) continue;
        const Real other = (cloth.x[q] - cloth.x[p]).squaredNorm();
        if (!(edge > other * Real(1 + 1e-5))) return false;
    }
    return true;
}

}  // namespace

void addMeshSprings(Cloth& cloth, const ClothSpec& spec) {
    const std::size_t n = cloth.particleCount();
    std::vector<Edge> edges;  // in order of first use: the spring order is deterministic
    std::unordered_map<std::uint64_t, std::size_t> edgeOf;
    edges.reserve(cloth.triangles.size() * 3 / 2 + 3);
    edgeOf.reserve(cloth.triangles.size() * 3 / 2 + 3);
    for (std::size_t t = 0; t < cloth.triangles.size(); ++t) {
        const auto& tri = cloth.triangles.v[t];
        for (Index c : tri)
            if (c < 0 || std::size_t(c) >= n)
                throw BuildError("cloth", "cloth mesh: triangle " + std::to_string(t) +
                                              " uses vertex " + std::to_string(c) + " of " +
                                              std::to_string(n));
        for (int k = 0; k < 3; ++k) {
            const Index a = tri[k], b = tri[(k + 1) % 3], opposite = tri[(k + 2) % 3];
            if (a == b) continue;
            const auto [it, inserted] = edgeOf.emplace(pairKey(a, b), edges.size());
            if (inserted) edges.push_back(Edge{std::min(a, b), std::max(a, b)});
            Edge& e = edges[it->second];
            if (e.triangles < 2) {
                e.opposite[e.triangles] = opposite;
                e.owner[e.triangles] = t;
            }
            ++e.triangles;
        }
    }

    // Pairs already given a class; the first class wins (structural, shear, bend).
    std::unordered_set<std::uint64_t> taken;
    taken.reserve(edges.size() * 2);
    for (const Edge& e : edges) taken.insert(pairKey(e.a, e.b));

    std::vector<std::pair<Index, Index>> shear, bend;
    for (const Edge& e : edges) {
        // Only a manifold interior edge has a well-defined pair of opposite vertices.
        if (e.triangles != 2) continue;
        const Index c = e.opposite[0], d = e.opposite[1];
        if (c == d) continue;
        const bool diagonal = isLongestEdge(cloth, cloth.triangles.v[e.owner[0]], e.a, e.b) &&
                              isLongestEdge(cloth, cloth.triangles.v[e.owner[1]], e.a, e.b);
        (diagonal ? shear : bend).emplace_back(std::min(c, d), std::max(c, d));
    }

    auto add = [&](Index a, Index b, const SpringClassSpec& springClass, SpringKind kind) {
        cloth.springs.add(a, b, (cloth.x[b] - cloth.x[a]).norm(), Real(springClass.stiffness),
                          Real(springClass.damping), kind);
    };
    if (generates(spec.structural))
        for (const Edge& e : edges) add(e.a, e.b, spec.structural, SpringKind::Structural);
    for (const auto& [a, b] : shear)
        if (taken.insert(pairKey(a, b)).second && generates(spec.shear))
            add(a, b, spec.shear, SpringKind::Shear);
    for (const auto& [a, b] : bend)
        if (taken.insert(pairKey(a, b)).second && generates(spec.bend))
            add(a, b, spec.bend, SpringKind::Bend);
}

}  // namespace weft
