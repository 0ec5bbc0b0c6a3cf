#pragma once
// The narrow phase over the broad phase's candidates: which pairs are closer than the
// thickness at the end of the substep, and which collide on the way there. Each search runs
// in parallel over the candidates and lists its pairs in candidate order, whatever the thread
// count; the caller resolves them one after the other, in that order, measuring each pair
// again with the positions as the pairs before it left them.

#include "CandidatePairs.h"
#include "ChunkLists.h"
#include "ContinuousImpact.h"
#include "MeshTopology.h"
#include "PairResponse.h"
#include "SpatialHash.h"

#include <weft/Types.h>

#include <span>
#include <vector>

namespace weft::self_collision {

// A candidate: vertexFace()[index], or edgeEdge()[index] when `edges`.
struct PairRef {
    Index index = 0;
    bool edges = false;
};

// What a search looks at: the particles' positions at the start of the substep and now.
struct PassInput {
    const MeshTopology& topology;
    const CandidatePairs& candidates;
    std::span<const Vec3> start;
    std::span<const Vec3> x;  // the cloth's positions, which the caller changes between searches
    // Each particle's deviation (CandidatePairs.h), measured again before each search.
    std::span<const Real> deviation;
    int threads = 1;
};

// The pair's particles: vertex, face, or first edge, second edge.
void pairParticles(const PassInput& in, PairRef ref, Index particles[4]);

// The contact of a pair closer than `thickness` at x, and their distance. False when it is
// not that close, or when its nearest points have changed sides since the start of the
// substep: then it crossed, and the continuous test handles it.
bool proximityContact(const PassInput& in, PairRef ref, double thickness, PairContact& contact,
                      double& distance);

// The pair's first impact on the straight paths from start to x (ContinuousImpact.h).
bool impactOf(const PassInput& in, PairRef ref, double gap, PairContact& contact, double& time);

class NarrowPhase {
public:
    // Every candidate that the deviations leave free to come within `reach`.
    void selectNear(const PassInput& in, Real reach, std::vector<PairRef>& near);
    // Every pair of `near` closer than `thickness` at x.
    void findClose(const PassInput& in, const std::vector<PairRef>& near, double thickness,
                   std::vector<PairRef>& found);
    // Every pair of `near` that collides between start and x; when `moved` is given, only
    // those with a particle flagged in it (the others are as the last search found them).
    void findImpacts(const PassInput& in, const std::vector<PairRef>& near, double gap,
                     const std::vector<char>* moved, std::vector<PairRef>& found);

private:
    std::vector<PairRef> vertexFaceFound_, edgeEdgeFound_;
    ChunkLists<PairRef> lists_;
};

}  // namespace weft::self_collision
