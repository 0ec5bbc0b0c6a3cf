#pragma once
// The broad phase: a Verlet list of the vertex-face and edge-edge pairs that may come within
// the thickness, kept over several substeps.
//
// A build fixes a reference position for every particle: where it is, moved on along its
// velocity by up to 0.3 skin (a particle in steady motion then keeps its list longer, and
// the responses of a substep still have 0.2 skin to move it before the list must go). The list
// holds every pair of primitives that share no vertex and whose boxes, each over its particles'
// start, current and reference positions, come within the margin (thickness + skin) of each other.
// A particle's deviation is its distance from its reference after a translation common to the whole
// cloth (the middle of the range of displacements: a cloth falling as one block keeps its list).
// While every deviation, at the start of the substep and now, is at most skin/2, the list is
// complete: two boxes more than the margin apart along an axis stay more than the thickness apart
// along it, on the whole straight path between the two positions. The first substep's path lies
// inside the boxes.
//
// Each pair also keeps the distance between its primitives at the reference positions: on the
// path, two primitives stay at least that distance, less the largest deviation of each side,
// apart. Most pairs of the list are neighbours a ring or two apart in the cloth, which that
// bound clears at the cost of a few loads.

#include "ChunkLists.h"
#include "MeshTopology.h"
#include "SpatialHash.h"

#include <weft/Types.h>

#include <cstddef>
#include <span>
#include <vector>

namespace weft::self_collision {

struct VertexFacePair {
    Index vertex = 0;
    Index triangle = 0;
    Real distance = 0;  // at the reference positions, rounded down
};
struct EdgePair {
    Index first = 0, second = 0;  // edge indices, first < second
    Real distance = 0;            // at the reference positions, rounded down
};

class CandidatePairs {
public:
    bool built() const { return built_; }
    void invalidate() { built_ = false; }
    double skin() const { return skin_; }

    // Builds the lists for the paths from `start` (none: empty) to `x`; `velocity` times
    // `dt` is the motion expected in the next substep (none: empty).
    void build(const MeshTopology& topology, std::span<const Vec3> start, std::span<const Vec3> x,
               std::span<const Vec3> velocity, Real dt, double thickness, double skin, int threads);

    // Every particle's deviation at `positions`, into `deviation` (sized to the particle
    // count); returns the largest. The lists must be built for this particle count.
    Real measureDeviations(const MeshTopology& topology, std::span<const Vec3> positions,
                           std::vector<Real>& deviation, int threads);

    const std::vector<VertexFacePair>& vertexFace() const { return vertexFace_; }
    const std::vector<EdgePair>& edgeEdge() const { return edgeEdge_; }
    std::size_t particleCount() const { return reference_.size(); }

private:
    void measureDistances(const MeshTopology& topology, int threads);

    bool built_ = false;
    double skin_ = 0;
    std::vector<Vec3> reference_;
    std::vector<Box> particleBoxes_, triangleBoxes_, edgeBoxes_;
    SpatialHash triangleHash_, edgeHash_;
    std::vector<VertexFacePair> vertexFace_;
    std::vector<EdgePair> edgeEdge_;
    ChunkLists<VertexFacePair> vertexFaceLists_;
    ChunkLists<EdgePair> edgeEdgeLists_;
    // measureDeviations' ranges of displacements and largest deviations, per chunk.
    std::vector<Vec3> chunkLo_, chunkHi_;
    std::vector<Real> chunkLargest_;
};

}  // namespace weft::self_collision
