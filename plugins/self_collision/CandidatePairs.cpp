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
// Particles, or triangles and edges, per chunk when computing their boxes.
constexpr std::size_t kParticleChunk = 1024;
constexpr std::size_t kBoxChunk = 2048;
// Vertices per chunk when measuring the deviations (a few nanoseconds each).
constexpr std::size_t kDeviationChunk = 1024;
// The reference leads a particle by its motion over this many substeps, at most 0.3 skin.
constexpr Real kLeadSubsteps = 2;
constexpr Real kLeadOfSkin = 0.3f;

// The larger of the two, a NaN counting as too far (the largest float).
Real atLeast(Real largest, Real d) {
    return d <= largest ? largest : (d > largest ? d : std::numeric_limits<Real>::max());
}

Box unite(const Box& a, const Box& b) { return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)}; }

Box grow(const Box& box, Real by) { return {box.lo.array() - by, box.hi.array() + by}; }

}  // namespace

Real CandidatePairs::measureDeviations(const MeshTopology& topology,
                                       std::span<const Vec3> positions,
                                       std::vector<Real>& deviation, int threads) {
    deviation.resize(positions.size());  // of the same size: no reallocation
    const std::vector<Index>& vertices = topology.vertices();
    const std::size_t chunks = chunkCount(vertices.size(), kDeviationChunk);
    chunkLo_.assign(chunks, Vec3::Constant(std::numeric_limits<Real>::max()));
    chunkHi_.assign(chunks, Vec3::Constant(-std::numeric_limits<Real>::max()));
    chunkLargest_.assign(chunks, 0);
    // The common translation is the middle of the range of displacements, from each chunk's
    // range: minima and maxima are exact in any order, so every chunk finds the same one.
    const Phase phases[] = {{vertices.size(), kDeviationChunk}, {vertices.size(), kDeviationChunk}};
    parallelPhases(threads, phases, [&](std::size_t phase, std::size_t begin, std::size_t end) {
        const std::size_t c = chunkIndex(begin, kDeviationChunk);
        if (phase == 0) {
            Vec3 lo = chunkLo_[c], hi = chunkHi_[c];
            for (std::size_t i = begin; i < end; ++i) {
                const Vec3 d = positions[vertices[i]] - reference_[vertices[i]];
                lo = lo.cwiseMin(d);
                hi = hi.cwiseMax(d);
            }
            chunkLo_[c] = lo;
            chunkHi_[c] = hi;
            return;
        }
        Vec3 lo = chunkLo_[0], hi = chunkHi_[0];
        for (std::size_t k = 1; k < chunks; ++k) {
            lo = lo.cwiseMin(chunkLo_[k]);
            hi = hi.cwiseMax(chunkHi_[k]);
        }
        const Vec3 shift = Real(0.5) * (lo + hi);
        Real largest = 0;
        for (std::size_t i = begin; i < end; ++i) {
            const Index p = vertices[i];
            const Real d = (positions[p] - reference_[p] - shift).norm();
            deviation[p] = d;
            largest = atLeast(largest, d);
        }
        chunkLargest_[c] = largest;
    });
    Real largest = 0;
    for (Real chunkLargest : chunkLargest_) largest = atLeast(largest, chunkLargest);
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
    parallelChunks(
        threads, vertexFaceCount + edgeEdge_.size(), kDistanceChunk,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < std::min(end, vertexFaceCount); ++i) {
                VertexFacePair& pair = vertexFace_[i];
                const Triangle& t = triangles[pair.triangle];
                pair.distance =
                    down(closestOnTriangle(at(pair.vertex), at(t[0]), at(t[1]), at(t[2])).distance);
            }
            for (std::size_t i = std::max(begin, vertexFaceCount); i < end; ++i) {
                EdgePair& pair = edgeEdge_[i - vertexFaceCount];
                const Edge& e = edges[pair.first];
                const Edge& f = edges[pair.second];
                pair.distance =
                    down(closestBetweenSegments(at(e[0]), at(e[1]), at(f[0]), at(f[1])).distance);
            }
        });
}

void CandidatePairs::build(const MeshTopology& topology, std::span<const Vec3> start,
                           std::span<const Vec3> x, std::span<const Vec3> velocity, Real dt,
                           double thickness, double skin, int threads) {
    built_ = true;
    skin_ = skin;
    const std::size_t n = x.size();
    const Real lead = kLeadOfSkin * Real(skin);
    const bool leads = velocity.size() == n;
    const bool paths = start.size() == n;
    const std::vector<Triangle>& triangles = topology.triangles();
    const std::vector<Edge>& edges = topology.edges();
    reference_.resize(n);
    particleBoxes_.resize(n);
    triangleBoxes_.resize(triangles.size());
    edgeBoxes_.resize(edges.size());
    // The particles' references and boxes, then the triangles' and edges' boxes (one range,
    // triangles first), then the two grids, each built whole by one thread: three phases of
    // one parallel job.
    const std::size_t primitives = triangles.size() + edges.size();
    const Phase phases[] = {{n, kParticleChunk}, {primitives, kBoxChunk}, {2, 1}};
    parallelPhases(threads, phases, [&](std::size_t phase, std::size_t begin, std::size_t end) {
        if (phase == 0) {
            for (std::size_t p = begin; p < end; ++p) {
                reference_[p] = x[p];
                if (leads) {
                    const Vec3 ahead = kLeadSubsteps * dt * velocity[p];
                    const Real length = ahead.norm();
                    if (length > 0 && std::isfinite(length))
                        reference_[p] += length <= lead ? ahead : Vec3(ahead * (lead / length));
                }
                Box box{x[p].cwiseMin(reference_[p]), x[p].cwiseMax(reference_[p])};
                if (paths) box = unite(box, Box{start[p], start[p]});
                particleBoxes_[p] = box;
            }
        } else if (phase == 1) {
            for (std::size_t k = begin; k < std::min(end, triangles.size()); ++k) {
                const Triangle& v = triangles[k];
                triangleBoxes_[k] =
                    unite(unite(particleBoxes_[v[0]], particleBoxes_[v[1]]), particleBoxes_[v[2]]);
            }
            for (std::size_t k = std::max(begin, triangles.size()); k < end; ++k) {
                const Edge& e = edges[k - triangles.size()];
                edgeBoxes_[k - triangles.size()] =
                    unite(particleBoxes_[e[0]], particleBoxes_[e[1]]);
            }
        } else {
            // The indexed boxes are not grown; a query's box is grown by the whole margin. The
            // indexed boxes stay small, and so do the cells. The edges' grid, the larger, first:
            // the calling thread takes it when no other thread comes.
            for (std::size_t k = begin; k < end; ++k) {
                if (k == 0)
                    edgeHash_.build(edgeBoxes_);
                else
                    triangleHash_.build(triangleBoxes_);
            }
        }
    });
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
