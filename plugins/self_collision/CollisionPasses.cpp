#include "CollisionPasses.h"

#include <weft/ClosestPoints.h>

#include <weft/Parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::self_collision {

namespace {

// Candidates per chunk (weft::parallelChunks): most cost a few loads, so chunks are long.
constexpr std::size_t kCandidateChunk = 4096;
// Near pairs per chunk: each may cost a continuous test.
constexpr std::size_t kNearChunk = 512;

// Whether the pair's primitives may be closer than `reach` on the substep's paths: not if
// their distance at the build, less the largest deviation of each side, is larger.
bool mayComeWithin(std::span<const Real> deviation, const Index* q, bool edges, Real built,
                   Real reach) {
    const Real first = edges ? std::max(deviation[q[0]], deviation[q[1]]) : deviation[q[0]];
    const Real second = edges ? std::max(deviation[q[2]], deviation[q[3]])
                              : std::max({deviation[q[1]], deviation[q[2]], deviation[q[3]]});
    return !(built - first - second > reach);
}

// Whether the boxes the two primitives sweep from start to x come within `reach`.
bool sweptBoxesMeet(const PassInput& in, const Index* q, bool edges, Real reach) {
    const int split = edges ? 2 : 1;
    Vec3 lo[2], hi[2];
    for (int side = 0; side < 2; ++side) {
        lo[side] = Vec3::Constant(std::numeric_limits<Real>::max());
        hi[side] = -lo[side];
    }
    for (int k = 0; k < 4; ++k) {
        const int side = k < split ? 0 : 1;
        const Vec3& a = in.start[q[k]];
        const Vec3& b = in.x[q[k]];
        lo[side] = lo[side].cwiseMin(a).cwiseMin(b);
        hi[side] = hi[side].cwiseMax(a).cwiseMax(b);
    }
    return ((lo[0].array() - reach) <= hi[1].array()).all() &&
           ((lo[1].array() - reach) <= hi[0].array()).all();
}

// Whether the planes (or, for two edges, the lines) of the pair's primitives are at least
// `reach` apart at x, in which case the primitives are too: a cheap reject before the nearest
// points. The particles are a vertex and a face, or two edges.
bool planesApart(std::span<const Vec3> x, const Index* q, bool edges, Real reach) {
    Vec3 n, offset;
    if (edges) {
        n = (x[q[1]] - x[q[0]]).cross(x[q[3]] - x[q[2]]);
        offset = x[q[2]] - x[q[0]];
    } else {
        n = (x[q[2]] - x[q[1]]).cross(x[q[3]] - x[q[1]]);
        offset = x[q[0]] - x[q[1]];
    }
    return std::abs(n.dot(offset)) > reach * n.norm();
}

}  // namespace

void pairParticles(const PassInput& in, PairRef ref, Index particles[4]) {
    if (ref.edges) {
        const EdgePair& pair = in.candidates.edgeEdge()[ref.index];
        const Edge& e = in.topology.edges()[pair.first];
        const Edge& f = in.topology.edges()[pair.second];
        particles[0] = e[0];
        particles[1] = e[1];
        particles[2] = f[0];
        particles[3] = f[1];
    } else {
        const VertexFacePair& pair = in.candidates.vertexFace()[ref.index];
        const Triangle& t = in.topology.triangles()[pair.triangle];
        particles[0] = pair.vertex;
        particles[1] = t[0];
        particles[2] = t[1];
        particles[3] = t[2];
    }
}

bool proximityContact(const PassInput& in, PairRef ref, double thickness, PairContact& contact,
                      double& distance) {
    pairParticles(in, ref, contact.particle);
    Vec3d y[4];
    for (int k = 0; k < 4; ++k) y[k] = in.x[contact.particle[k]].cast<double>();
    Vec3d plane;
    if (ref.edges) {
        const SegmentsClosest c = closestBetweenSegments(y[0], y[1], y[2], y[3]);
        distance = c.distance;
        contact.weight[0] = 1 - c.s;
        contact.weight[1] = c.s;
        contact.weight[2] = -(1 - c.t);
        contact.weight[3] = -c.t;
        plane = (y[1] - y[0]).cross(y[3] - y[2]);
    } else {
        const PointTriangleClosest c = closestOnTriangle(y[0], y[1], y[2], y[3]);
        distance = c.distance;
        contact.weight[0] = 1;
        for (int k = 0; k < 3; ++k) contact.weight[k + 1] = -c.weight[k];
        plane = (y[2] - y[1]).cross(y[3] - y[1]);
    }
    if (!(distance < thickness)) return false;
    Vec3d r = Vec3d::Zero(), r0 = Vec3d::Zero();
    for (int k = 0; k < 4; ++k) {
        r += contact.weight[k] * y[k];
        r0 += contact.weight[k] * in.start[contact.particle[k]].cast<double>();
    }
    // The direction between the nearest points; at a distance lost in rounding, the plane's
    // normal, turned to the side the pair started on.
    if (distance > 1e-9 * thickness) {
        contact.normal = r / distance;
    } else if (plane.norm() > 0) {
        contact.normal = plane.normalized();
        if (contact.normal.dot(r0) < 0) contact.normal = -contact.normal;
    } else {
        return false;
    }
    return contact.normal.dot(r0) >= 0;
}

bool impactOf(const PassInput& in, PairRef ref, double gap, PairContact& contact, double& time) {
    pairParticles(in, ref, contact.particle);
    PairMotion motion;
    for (int k = 0; k < 4; ++k) {
        motion.start[k] = in.start[contact.particle[k]].cast<double>();
        motion.end[k] = in.x[contact.particle[k]].cast<double>();
    }
    Impact impact;
    const bool hit =
        ref.edges ? edgeEdgeImpact(motion, gap, impact) : vertexFaceImpact(motion, gap, impact);
    if (!hit) return false;
    for (int k = 0; k < 4; ++k) contact.weight[k] = impact.weight[k];
    contact.normal = impact.normal;
    time = impact.time;
    return true;
}

void NarrowPhase::selectNear(const PassInput& in, Real reach, std::vector<PairRef>& near) {
    const std::vector<VertexFacePair>& vf = in.candidates.vertexFace();
    const std::vector<EdgePair>& ee = in.candidates.edgeEdge();
    const auto select = [&](bool edges) {
        return [&, edges](std::size_t begin, std::size_t end, std::vector<PairRef>& out) {
            Index q[4];
            for (std::size_t i = begin; i < end; ++i) {
                const PairRef ref{Index(i), edges};
                pairParticles(in, ref, q);
                const Real built = edges ? ee[i].distance : vf[i].distance;
                if (mayComeWithin(in.deviation, q, edges, built, reach)) out.push_back(ref);
            }
        };
    };
    lists_.run(in.threads, vf.size(), kCandidateChunk, vertexFaceFound_, select(false));
    lists_.run(in.threads, ee.size(), kCandidateChunk, edgeEdgeFound_, select(true));
    near = vertexFaceFound_;
    near.insert(near.end(), edgeEdgeFound_.begin(), edgeEdgeFound_.end());
}

void NarrowPhase::findClose(const PassInput& in, const std::vector<PairRef>& near, double thickness,
                            std::vector<PairRef>& found) {
    const Real reach = Real(thickness);
    lists_.run(in.threads, near.size(), kNearChunk, found,
               [&](std::size_t begin, std::size_t end, std::vector<PairRef>& out) {
                   PairContact contact;
                   double distance;
                   Index q[4];
                   for (std::size_t i = begin; i < end; ++i) {
                       const PairRef ref = near[i];
                       pairParticles(in, ref, q);
                       const Real built = ref.edges
                                              ? in.candidates.edgeEdge()[ref.index].distance
                                              : in.candidates.vertexFace()[ref.index].distance;
                       if (mayComeWithin(in.deviation, q, ref.edges, built, reach) &&
                           !planesApart(in.x, q, ref.edges, Real(1.001) * reach) &&
                           proximityContact(in, ref, thickness, contact, distance))
                           out.push_back(ref);
                   }
               });
}

void NarrowPhase::findImpacts(const PassInput& in, const std::vector<PairRef>& near, double gap,
                              const std::vector<char>* moved, std::vector<PairRef>& found) {
    const Real reach = Real(gap);
    lists_.run(in.threads, near.size(), kNearChunk, found,
               [&](std::size_t begin, std::size_t end, std::vector<PairRef>& out) {
                   PairContact contact;
                   double time;
                   Index q[4];
                   for (std::size_t i = begin; i < end; ++i) {
                       const PairRef ref = near[i];
                       pairParticles(in, ref, q);
                       if (moved &&
                           !((*moved)[q[0]] | (*moved)[q[1]] | (*moved)[q[2]] | (*moved)[q[3]]))
                           continue;
                       const Real built = ref.edges
                                              ? in.candidates.edgeEdge()[ref.index].distance
                                              : in.candidates.vertexFace()[ref.index].distance;
                       if (mayComeWithin(in.deviation, q, ref.edges, built, reach) &&
                           sweptBoxesMeet(in, q, ref.edges, reach) &&
                           impactOf(in, ref, gap, contact, time))
                           out.push_back(ref);
                   }
               });
}

}  // namespace weft::self_collision
