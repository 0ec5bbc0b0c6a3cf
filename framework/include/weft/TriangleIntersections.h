#pragma once
// Exact triangle-triangle intersection, and the pairs of a cloth's triangles that intersect
// although the mesh does not join them: the measure of a self-collision failure.
//
// "Intersect" means having a common point: the triangles are closed sets (boundary included),
// so crossing, touching at a vertex, along an edge or at a single point of an edge, and
// coplanar overlap all count, while any gap, however small, does not. Touching counts because
// cloth must keep a gap between its layers: two layers that touch have already failed.
//
// The decision is exact on the float inputs: it is built only on the signs of exact
// orientation predicates (ExactPredicates.h), so it never contradicts itself near degenerate
// configurations, and it gives the same answer for either order of the triangles and any
// order of their vertices. Degenerate triangles (collinear vertices, or one point) are the
// segment or point they cover.

#include <weft/Cloth.h>
#include <weft/Types.h>

#include <cstddef>
#include <vector>

namespace weft {

// Whether triangles (a0, a1, a2) and (b0, b1, b2) have a common point. Finite inputs only.
bool trianglesIntersect(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                        const Vec3& b1, const Vec3& b2);

// Two triangles of a cloth by their index in cloth.triangles, first < second.
struct TrianglePair {
    Index first = 0;
    Index second = 0;
    friend bool operator==(const TrianglePair&, const TrianglePair&) = default;
};

// Every pair of cloth.triangles that intersect and share no vertex index, ordered by first
// then second. Pairs that share a vertex are joined by the mesh and always touch there, so
// they are left out whatever their geometry. A broad phase (a uniform grid of the triangles'
// bounding boxes) keeps the cost near linear in the number of triangles for a cloth whose
// triangles are of similar size.
std::vector<TrianglePair> intersectingTrianglePairs(const Cloth& cloth);

// The number of those pairs.
std::size_t countIntersectingTrianglePairs(const Cloth& cloth);

}  // namespace weft
