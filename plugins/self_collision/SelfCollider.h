#pragma once
// Self-collision: keeps the parts of a cloth that are not neighbours in its mesh from
// passing through each other, after the approach of Bridson, Fedkiw and Anderson, "Robust
// treatment of collisions, contact and friction for cloth animation" (SIGGRAPH 2002).
//
// Each call, once per substep after the integrator, works on the particles' straight paths
// from StepContext::startPositions (where the substep started, free of intersections) to
// cloth.x:
//
// 1. Proximity. Vertex-face and edge-edge pairs closer than `thickness` at the end of the
//    substep are pushed apart along the line between their nearest points until they are
//    `thickness` apart, the correction shared by inverse mass (a pinned particle, inverse
//    mass 0, never moves), with Coulomb friction `mu` on the tangential part of the pair's
//    relative motion over the substep.
// 2. Continuous collision detection (Provot 1997): pairs whose paths meet are found with
//    the coplanarity cubic (ContinuousImpact.h) and pushed apart at their end positions, to
//    the side they came from; a few passes, each testing again the pairs whose particles
//    the last pass moved.
// 3. Fail-safe. Pairs that still collide after those passes have their free particles
//    put back where the substep started them, where the mesh was free of intersections, and
//    the pairs touching those particles are tested again, until no pair collides. Every
//    round puts back at least one more particle, so the loop ends; at worst the whole cloth
//    stays where it started the substep. This plays the part of Bridson's rigid impact
//    zones (Bridson 2002; Harmon et al. 2008) more crudely, but just as surely: no two
//    triangles that share no vertex ever pass through each other.
//
// It runs after the solid colliders (Collider::keepsClothApartFromItself) and respects them
// (SolidSupport.h): a particle resting on a solid does not move in the responses, and one
// that they still carried into a solid is put back to its start like those of the
// fail-safe, where the solids had left it.
//
// Without start positions (a caller driving one stage with no Simulation) only the
// proximity stage runs, with the relative motion taken from the velocities. Every position
// change adds change / dt to the particle's velocity, so that the integrator's velocities
// agree with its positions. Pairs that share a vertex are never tested; the broad phase is a
// Verlet list (CandidatePairs.h) over the mesh of MeshTopology.h, rebuilt when the triangles
// change (tearing), with a second list inside it of the pairs near enough to be measured.
// Every search is parallel and lists its pairs in candidate order, and every response is
// serial in that order, so the result is the same for any thread count.

#include "CandidatePairs.h"
#include "CollisionPasses.h"
#include "MeshTopology.h"
#include "SolidSupport.h"

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Stateful.h>

#include <span>
#include <vector>

namespace weft::self_collision {

class SelfCollider final : public Collider, public Stateful {
public:
    SelfCollider();

    // Checks the thickness (it must be positive) and forgets the last cloth's mesh.
    void attach(Cloth& cloth) override;
    void resolve(const StepContext& context, Cloth& cloth) override;
    // The cloth is no solid: every point is outside.
    Real signedDistance(const Vec3& p) const override;
    // Runs after the solids, so that it sees where they put the cloth.
    bool keepsClothApartFromItself() const override { return true; }

    // Stateful: the broad phase's lists and the mesh they were built for, which decide the
    // order in which pairs respond; shared between saved states while they are unchanged.
    std::shared_ptr<const ComponentState> saveState(
        const std::shared_ptr<const ComponentState>& previous) const override;
    void restoreState(const ComponentState& state) override;

private:
    // Rebuilds the candidates unless they cover the paths from `start` to cloth.x, and
    // measures the deviations that the searches read; returns whether it rebuilt.
    bool coverPaths(const StepContext& context, std::span<const Vec3> start, bool paths,
                    Cloth& cloth);
    // Selects again the candidates near enough to be searched, unless the deviations have
    // grown by less than half the slack since the last selection (a second Verlet list,
    // inside the first).
    void selectNear(const PassInput& in, bool rebuilt);
    void keepApart(const PassInput& in, Cloth& cloth);
    void resolveImpacts(const StepContext& context, const PassInput& in, Cloth& cloth);
    void separateImpact(const PassInput& in, PairRef ref, Cloth& cloth);
    bool revertToStart(const PassInput& in, Cloth& cloth);
    // Puts back to their start the particles that the responses carried deeper into a solid
    // than its thickness allows (SolidSupport.h); returns whether it put any back.
    bool putBackFromSolids(const PassInput& in, Cloth& cloth);
    void markMoved(const PairContact& contact);
    // Throws when the candidates just built show a cloth collapsed onto itself.
    void refuseCollapsedCloth() const;
    double skin() const;

    double thickness_ = 0.004;
    double mu_ = 0.2;

    MeshTopology topology_;
    CandidatePairs candidates_;
    NarrowPhase narrow_;
    SolidSupport support_;
    double meanEdge_ = 0;             // of the rest mesh, for the broad phase's skin
    std::vector<Vec3> entry_;         // cloth.x when the call began
    std::vector<Vec3> assumedStart_;  // x - dt v, without start positions
    // CandidatePairs::measureDeviations at the start of the substep and now, and the larger.
    std::vector<Real> startDeviation_, endDeviation_, deviation_;
    Real startLargest_ = 0;       // the largest of startDeviation_
    bool startMeasured_ = false;  // in this call
    bool builtThisCall_ = false;
    std::vector<char> moved_, reverted_;
    std::vector<PairRef> near_, found_;
    std::vector<Real> nearDeviation_;  // deviation_ when near_ was selected
    bool nearValid_ = false;
    // Counted up whenever the mesh, the candidates or the near pairs change, for saveState.
    std::uint64_t topologyGeneration_ = 0, candidatesGeneration_ = 0, nearGeneration_ = 0;
    struct State;
};

}  // namespace weft::self_collision
