#include "CandidatePairs.h"

#include <weft/ClosestPoints.h>

#include <weft/Parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::self_collision {

namespace {

// Chunks of the parallel loops (weft::parallelChunks), each a few tens of microseconds: vertices
// or edges per chunk of the queries (a query costs a few hundred nanoseconds), pairs per chunk
// when measuring their distances (a few tens of nanoseconds each).
constexpr std::size_t kQueryChunk = 128;
constexpr std::size_t kDistanceChunk = 1024;
// The reference leads a particle by its motion over this many substeps, at most 0.3 skin.
constexpr Real kLeadSubsteps = 2;
constexpr Real kLeadOfSkin = 0.3f;

Box unite(const Box& a, const Box& b) { return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)}; }

Box grow(const Box& box, Real by) { return {box.lo.array() - by, box.hi.array() + by}; }

}  // namespace

Real CandidatePairs::measureDeviations(const MeshTopology& topology,
                                       std::span<const Vec3> positions,
                                       std::vector<Real>& deviation) const {
    deviation.resize(positions.size());  // of the same size: no reallocation
    const std::vector<Index>& vertices = topology.vertices();
    Vec3 lo = Vec3::Constant(std::numeric_limits<Real>::max()), hi = -lo;
    for (Index p : vertices) {
        const Vec3 d = positions[p] - reference_[p];
        lo = lo.cwiseMin(d);
        hi = hi.cwiseMax(d);
    }
    const Vec3 shift = vertices.empty() ? Vec3(Vec3::Zero()) : Vec3(Real(0.5) * (lo + hi));
    Real largest = 0;
    for (Index p : vertices) {
        const Real d = (positions[p] - reference_[p] - shift).norm();
        deviation[p] = d;
        // Written so that a NaN counts as too far.
        largest = d <= largest ? largest : (d > largest ? d : std::numeric_limits<Real>::max());
    }
    return largest;
}

void CandidatePairs::measureDistances(const MeshTopology& topology, int threads) {
    const std::vector<Triangle>& triangles = topology.triangles();
    const std::vector<Edge>& edges = topology.edges();
    const auto at = [&](Index p) { return reference_[p].cast<double>(); };
    // Rounded down, by more than the rounding of the float deviations it is compared with.
    const auto down = [](double d) { return Real(d * (1 - 1e-6) - 1e-6); };
    // Both lists as one range: vertex-face pairs, then edge-edge pairs.
    const std::size_t vertexFaceCount = vertexFace_.size();
    parallelChunks(threads, vertexFaceCount + edgeEdge_.size(), kDistanceChunk,
                   [&](std::size_t begin, std::size_t end) {
                       for (std::size_t i = begin; i < std::min(end, vertexFaceCount); ++i) {
                           VertexFacePair& pair = vertexFace_[i];
                           const Triangle& t = triangles[pair.triangle];
                           pair.distance = down(
                               closestOnTriangle(at(pair.vertex), at(t[0]), at(t[1]), at(t[2]))
                                   .distance);
                       }
                       for (std::size_t i = std::max(begin, vertexFaceCount); i < end; ++i) {
                           EdgePair& pair = edgeEdge_[i - vertexFaceCount];
                           const Edge& e = edges[pair.first];
                           const Edge& f = edges[pair.second];
                           pair.distance = down(
                               closestBetweenSegments(at(e[0]), at(e[1]), at(f[0]), at(f[1]))
                                   .distance);
                       }
                   });
}

void CandidatePairs::build(const MeshTopology& topology, std::span<const Vec3> start,
                           std::span<const Vec3> x, std::span<const Vec3> velocity, Real dt,
                           double thickness, double skin, int threads) {
    built_ = true;
    skin_ = skin;
    const std::size_t n = x.size();
    reference_.assign(x.begin(), x.end());
    const Real lead = kLeadOfSkin * Real(skin);
    if (velocity.size() == n) {
        for (std::size_t p = 0; p < n; ++p) {
            const Vec3 ahead = kLeadSubsteps * dt * velocity[p];
            const Real length = ahead.norm();
            if (length > 0 && std::isfinite(length))
                reference_[p] += length <= lead ? ahead : Vec3(ahead * (lead / length));
        }
    }
    particleBoxes_.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        Box box{x[p].cwiseMin(reference_[p]), x[p].cwiseMax(reference_[p])};
        if (start.size() == n) box = unite(box, Box{start[p], start[p]});
        particleBoxes_[p] = box;
    }
    const std::vector<Triangle>& triangles = topology.triangles();
    const std::vector<Edge>& edges = topology.edges();
    triangleBoxes_.resize(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& v = triangles[t];
        triangleBoxes_[t] =
            unite(unite(particleBoxes_[v[0]], particleBoxes_[v[1]]), particleBoxes_[v[2]]);
    }
    edgeBoxes_.resize(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e)
        edgeBoxes_[e] = unite(particleBoxes_[edges[e][0]], particleBoxes_[edges[e][1]]);
    // The indexed boxes are not grown; a query's box is grown by the whole margin. The
    // indexed boxes stay small, and so do the cells.
    triangleHash_.build(triangleBoxes_);
    edgeHash_.build(edgeBoxes_);
    const Real margin = Real(thickness + skin);

    const std::vector<Index>& vertices = topology.vertices();
    vertexFaceLists_.run(threads, vertices.size(), kQueryChunk, vertexFace_,
                         [&](std::size_t begin, std::size_t end, std::vector<VertexFacePair>& out) {
                             for (std::size_t i = begin; i < end; ++i) {
                                 const Index p = vertices[i];
                                 triangleHash_.forEachOverlap(grow(particleBoxes_[p], margin),
                                                              [&](std::int32_t t) {
                                                                  if (!hasVertex(triangles[t], p))
                                                                      out.push_back({p, t, 0});
                                                              });
                             }
                         });
    // Each pair once: the second edge's index is above the first's.
    edgeEdgeLists_.run(threads, edges.size(), kQueryChunk, edgeEdge_,
                       [&](std::size_t begin, std::size_t end, std::vector<EdgePair>& out) {
                           for (std::size_t e = begin; e < end; ++e) {
                               edgeHash_.forEachOverlap(
                                   grow(edgeBoxes_[e], margin),
                                   [&](std::int32_t f) {
                                       if (!sharesVertex(edges[e], edges[f]))
                                           out.push_back({Index(e), f, 0});
                                   },
                                   std::int32_t(e));
                           }
                       });
    measureDistances(topology, threads);
}

}  // namespace weft::self_collision
