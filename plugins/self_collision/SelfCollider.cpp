#include "SelfCollider.h"

#include <weft/Parallel.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>
#include <string>

namespace weft::self_collision {

namespace {

// Continuous passes that push colliding pairs apart before the fail-safe takes over.
constexpr int kImpulsePasses = 4;
// The tiny gap of the continuous test, as a fraction of the thickness: a pair closer than it
// collides. Far above the rounding of float positions, far below anything visible.
constexpr double kGapFraction = 1e-3;
constexpr double kSmallestGap = 1e-7;
// Where the continuous response leaves a colliding pair, as a fraction of the thickness:
// clear of the gap, and the next proximity stage takes it to the full thickness.
constexpr double kImpactSeparation = 0.5;

// The largest thickness: layers kept further apart do not fold.
constexpr double kMaxThickness = 0.1;

// Candidate pairs per vertex and edge of the cloth beyond which it has collapsed onto itself
// (every particle within the thickness of most of the others: a cloth squashed to a point by
// out-of-range parameters). A folded pile of cloth has a few tens; past this bound a step
// would take minutes, so it fails instead, saying why.
constexpr std::size_t kCollapsedPairsPerPrimitive = 256;

}  // namespace

SelfCollider::SelfCollider() {
    params()
        .real("thickness", thickness_, 0.004)
        // Every pair of the cloth within the thickness is tested at each substep: at 0.5 m a
        // 48 x 48 sheet took minutes a step, and the editor waited on it.
        .range(0, kMaxThickness)
        .unit("m")
        .group("Self collision")
        .help("Distance that parts of the cloth which are not neighbours in its mesh keep "
              "between them; must be positive, at most 0.1 m.");
    params()
        .real("mu", mu_, 0.2)
        .range(0, 10)
        .group("Self collision")
        .help("Coulomb friction coefficient between layers of the cloth in contact.");
}

void SelfCollider::attach(Cloth& cloth) {
    if (!(thickness_ > 0)) {
        throw ParameterError("", "thickness",
                             std::to_string(thickness_) +
                                 " keeps nothing apart; expected a thickness greater than 0 m");
    }
    topology_.clear();
    candidates_.invalidate();
    nearValid_ = false;
    ++topologyGeneration_;
    ++candidatesGeneration_;
    ++nearGeneration_;
    (void)cloth;
}

Real SelfCollider::signedDistance(const Vec3&) const {
    return std::numeric_limits<Real>::infinity();
}

void SelfCollider::refuseCollapsedCloth() const {
    const std::size_t primitives = topology_.vertices().size() + topology_.edges().size();
    const std::size_t pairs = candidates_.vertexFace().size() + candidates_.edgeEdge().size();
    if (pairs <= kCollapsedPairsPerPrimitive * std::max<std::size_t>(primitives, 1)) return;
    throw std::runtime_error(
        "the cloth has collapsed onto itself: " + std::to_string(pairs) +
        " pairs of its vertices, triangles and edges are within thickness + skin (" +
        std::to_string(thickness_ + skin()) + " m) of each other, more than " +
        std::to_string(kCollapsedPairsPerPrimitive) + " per vertex and edge (" +
        std::to_string(primitives) +
        "); a parameter out of range (a huge damping or stiffness, a tiny size) squashed it");
}

double SelfCollider::skin() const {
    // A quarter of the mean edge, as the pile scene measures best: a smaller skin rebuilds the
    // list too often, a larger one finds too many pairs per build.
    return std::max(thickness_, 0.25 * meanEdge_);
}

void SelfCollider::resolve(const StepContext& context, Cloth& cloth) {
    const std::size_t n = cloth.particleCount();
    // Triangles change between steps (tearing, editing), never within one: their indices are
    // compared at a step's first substep, their count at every call.
    if (topology_.update(cloth, context.substep == 0)) {
        candidates_.invalidate();
        nearValid_ = false;
        ++topologyGeneration_;
        ++candidatesGeneration_;
        ++nearGeneration_;
        double total = 0;
        for (const Edge& e : topology_.edges())
            total += (cloth.restX[e[0]] - cloth.restX[e[1]]).norm();
        meanEdge_ = topology_.edges().empty() ? 0 : total / double(topology_.edges().size());
    }
    if (topology_.triangles().empty()) return;
    // The positions as the call found them, copied on the step's threads, each the particles it
    // works on through the step (a serial pass would read every thread's positions into one
    // core's cache, and each thread would have to take its lines back before writing them).
    // A non-finite position of a vertex has no place in a spatial grid; the Simulation reports
    // it. Particles outside the mesh do not count, which only the rare failing case looks at.
    entry_.resize(n);
    std::atomic<bool> finite{true};
    parallelFor(
        context.threads, n,
        [&](std::size_t begin, std::size_t end) {
            bool all = true;
            for (std::size_t p = begin; p < end; ++p) {
                entry_[p] = cloth.x[p];
                all = all && entry_[p].allFinite();
            }
            if (!all) finite.store(false, std::memory_order_relaxed);
        },
        kParticleLoopGrain);
    if (!finite.load())
        for (Index p : topology_.vertices())
            if (!cloth.x[p].allFinite()) return;

    const bool paths = context.startPositions.size() == n;
    std::span<const Vec3> start = context.startPositions;
    if (!paths) {
        assumedStart_.resize(n);
        for (std::size_t p = 0; p < n; ++p) assumedStart_[p] = cloth.x[p] - context.dt * cloth.v[p];
        start = assumedStart_;
    }
    support_.begin(context.colliders, cloth.invMass, thickness_);
    startMeasured_ = builtThisCall_ = false;
    // Sized before `in` looks at them.
    startDeviation_.resize(n);
    endDeviation_.resize(n);
    deviation_.resize(n);
    const bool rebuilt = coverPaths(context, start, paths, cloth);
    const PassInput in{topology_, candidates_, start, cloth.x, deviation_, context.threads};
    selectNear(in, rebuilt);
    keepApart(in, cloth);
    if (paths) resolveImpacts(context, in, cloth);

    if (!(context.dt > 0)) return;
    const Real invDt = Real(1) / context.dt;
    parallelFor(
        context.threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p)
                if (cloth.x[p] != entry_[p]) cloth.v[p] += (cloth.x[p] - entry_[p]) * invDt;
        },
        kParticleLoopGrain);
}

bool SelfCollider::coverPaths(const StepContext& context, std::span<const Vec3> start, bool paths,
                              Cloth& cloth) {
    const std::size_t n = cloth.particleCount();
    const Real half = Real(0.5 * skin());
    bool rebuilt = false;
    bool covered =
        candidates_.built() && candidates_.particleCount() == n && candidates_.skin() == skin();
    if (covered && paths && !startMeasured_) {
        startLargest_ =
            candidates_.measureDeviations(topology_, start, startDeviation_, context.threads);
        startMeasured_ = true;
    }
    // The start of the substep is inside the boxes of a build made in this call.
    covered =
        covered && (builtThisCall_ || !paths || startLargest_ <= half) &&
        candidates_.measureDeviations(topology_, cloth.x, endDeviation_, context.threads) <= half;
    if (!covered) {
        rebuilt = true;
        candidates_.build(topology_, paths ? start : std::span<const Vec3>(), cloth.x, cloth.v,
                          context.dt, thickness_, skin(), context.threads);
        refuseCollapsedCloth();
        ++candidatesGeneration_;
        builtThisCall_ = true;
        if (paths) {
            startLargest_ =
                candidates_.measureDeviations(topology_, start, startDeviation_, context.threads);
            startMeasured_ = true;
        }
        candidates_.measureDeviations(topology_, cloth.x, endDeviation_, context.threads);
    }
    // Without paths only the end counts (the start deviations are not measured then).
    parallelFor(
        context.threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p)
                deviation_[p] =
                    paths ? std::max(startDeviation_[p], endDeviation_[p]) : endDeviation_[p];
        },
        kParticleLoopGrain);
    return rebuilt;
}

void SelfCollider::selectNear(const PassInput& in, bool rebuilt) {
    // Pairs left out stay at least this much farther apart than the thickness until the
    // deviations have grown by half of it.
    const Real slack = Real(thickness_);
    bool valid = nearValid_ && !rebuilt && nearDeviation_.size() == deviation_.size();
    if (valid)
        for (Index p : topology_.vertices())
            if (!(deviation_[p] <= nearDeviation_[p] + Real(0.5) * slack)) {
                valid = false;
                break;
            }
    if (valid) return;
    narrow_.selectNear(in, Real(thickness_) + slack, near_);
    nearDeviation_ = deviation_;
    nearValid_ = true;
    ++nearGeneration_;
}

void SelfCollider::keepApart(const PassInput& in, Cloth& cloth) {
    narrow_.findClose(in, near_, thickness_, found_);
    PairContact contact;
    double distance;
    for (const PairRef& ref : found_) {
        if (!proximityContact(in, ref, thickness_, contact, distance)) continue;
        const double depth = thickness_ - distance;
        support_.weigh(contact, ref.edges, cloth.x);
        if (pushApart(contact, depth, cloth.x))
            applyFriction(contact, depth, mu_, in.start, cloth.x);
    }
}

void SelfCollider::markMoved(const PairContact& contact) {
    for (Index p : contact.particle) moved_[p] = 1;
}

void SelfCollider::separateImpact(const PassInput& in, PairRef ref, Cloth& cloth) {
    const double gap = std::max(kGapFraction * thickness_, kSmallestGap);
    PairContact contact;
    double time;
    // Measured again: the pairs before it may have moved its particles.
    if (!impactOf(in, ref, gap, contact, time)) return;
    const double atEnd = separation(contact, in.x);
    const double atStart = separation(contact, in.start);
    double depth = kImpactSeparation * thickness_ - atEnd;
    // A pair that grazes within the gap mid-substep and ends clear: move its end so that
    // the path clears the gap at the time it touched.
    if (time > 0) {
        const double atTime = (1 - time) * atStart + time * atEnd;
        depth = std::max(depth, std::min((2 * gap - atTime) / time, thickness_));
    }
    if (!(depth > 0)) return;
    support_.weigh(contact, ref.edges, cloth.x);
    if (pushApart(contact, depth, cloth.x)) markMoved(contact);
}

bool SelfCollider::revertToStart(const PassInput& in, Cloth& cloth) {
    bool any = false;
    Index particles[4];
    for (const PairRef& ref : found_) {
        pairParticles(in, ref, particles);
        for (Index p : particles) {
            if (cloth.invMass[p] == Real(0) || reverted_[p]) continue;
            cloth.x[p] = in.start[p];
            reverted_[p] = moved_[p] = 1;
            support_.hold(p);
            any = true;
        }
    }
    return any;
}

bool SelfCollider::putBackFromSolids(const PassInput& in, Cloth& cloth) {
    if (!support_.anySolid()) return false;
    bool any = false;
    for (Index p : topology_.vertices()) {
        if (reverted_[p] || cloth.x[p] == entry_[p] || !support_.tooDeep(cloth.x[p])) continue;
        cloth.x[p] = in.start[p];
        reverted_[p] = moved_[p] = 1;
        support_.hold(p);
        any = true;
    }
    return any;
}

void SelfCollider::resolveImpacts(const StepContext& context, const PassInput& in, Cloth& cloth) {
    const double gap = std::max(kGapFraction * thickness_, kSmallestGap);
    moved_.assign(cloth.particleCount(), 0);
    reverted_.assign(cloth.particleCount(), 0);
    // Test every candidate, not only those the last pass moved. Only the first pass needs to:
    // a pair whose particles no pass has moved since it was tested cannot collide now, and a
    // rebuilt list holds no new colliding pair of unmoved particles (the old list held every
    // pair that could collide).
    bool all = true;
    for (int pass = 0;; ++pass) {
        // The responses may have carried particles beyond the list's skin.
        const bool rebuilt = coverPaths(context, in.start, true, cloth);
        selectNear(in, rebuilt);
        narrow_.findImpacts(in, near_, gap, all ? nullptr : &moved_, found_);
        all = false;
        std::fill(moved_.begin(), moved_.end(), 0);
        if (found_.empty()) {
            // Free of impacts; what the responses carried into a solid goes back, and the
            // pairs it touches are tested again.
            if (!putBackFromSolids(in, cloth)) return;
            continue;
        }
        if (pass < kImpulsePasses) {
            for (const PairRef& ref : found_) separateImpact(in, ref, cloth);
        } else if (!revertToStart(in, cloth) && !putBackFromSolids(in, cloth)) {
            return;  // what still collides involves only pinned or reverted particles
        }
    }
}

struct SelfCollider::State final : ComponentState {
    struct Lists {
        MeshTopology topology;
        double meanEdge = 0;
    };
    std::uint64_t topologyGeneration = 0, candidatesGeneration = 0, nearGeneration = 0;
    std::shared_ptr<const Lists> mesh;
    std::shared_ptr<const CandidatePairs> candidates;
    std::vector<PairRef> near;
    std::vector<Real> nearDeviation;
    bool nearValid = false;

    std::size_t candidateBytes() const {
        // The pairs, and an estimate of the rest: each particle's reference position, the
        // boxes of its share of triangles and edges and their entries in the hashes.
        if (!candidates) return 0;
        return sizeof(CandidatePairs) + candidates->vertexFace().size() * sizeof(VertexFacePair) +
               candidates->edgeEdge().size() * sizeof(EdgePair) + candidates->particleCount() * 256;
    }
    std::size_t meshBytes() const {
        return mesh ? sizeof(Lists) + mesh->topology.triangles().size() * 48 : 0;
    }
    std::size_t ownBytes() const {
        return sizeof(*this) + near.size() * sizeof(PairRef) + nearDeviation.size() * sizeof(Real);
    }
    std::size_t bytes() const override { return ownBytes() + candidateBytes() + meshBytes(); }
    std::size_t bytesBeyond(const ComponentState* previous) const override {
        if (previous == this) return 0;
        const auto* before = dynamic_cast<const State*>(previous);
        std::size_t total = ownBytes();
        if (!before || before->candidates != candidates) total += candidateBytes();
        if (!before || before->mesh != mesh) total += meshBytes();
        return total;
    }
};

std::shared_ptr<const ComponentState> SelfCollider::saveState(
    const std::shared_ptr<const ComponentState>& previous) const {
    const auto* before = dynamic_cast<const State*>(previous.get());
    if (before && before->topologyGeneration == topologyGeneration_ &&
        before->candidatesGeneration == candidatesGeneration_ &&
        before->nearGeneration == nearGeneration_)
        return previous;
    auto state = std::make_shared<State>();
    state->topologyGeneration = topologyGeneration_;
    state->candidatesGeneration = candidatesGeneration_;
    state->nearGeneration = nearGeneration_;
    if (before && before->topologyGeneration == topologyGeneration_)
        state->mesh = before->mesh;
    else
        state->mesh = std::make_shared<State::Lists>(State::Lists{topology_, meanEdge_});
    if (before && before->candidatesGeneration == candidatesGeneration_)
        state->candidates = before->candidates;
    else
        state->candidates = std::make_shared<CandidatePairs>(candidates_);
    state->near = near_;
    state->nearDeviation = nearDeviation_;
    state->nearValid = nearValid_;
    return state;
}

void SelfCollider::restoreState(const ComponentState& state) {
    const auto* saved = dynamic_cast<const State*>(&state);
    if (!saved || !saved->mesh || !saved->candidates) return;
    topology_ = saved->mesh->topology;
    meanEdge_ = saved->mesh->meanEdge;
    candidates_ = *saved->candidates;
    near_ = saved->near;
    nearDeviation_ = saved->nearDeviation;
    nearValid_ = saved->nearValid;
    // The lists are those of the saved state again: a save before they change shares them.
    topologyGeneration_ = saved->topologyGeneration;
    candidatesGeneration_ = saved->candidatesGeneration;
    nearGeneration_ = saved->nearGeneration;
}

}  // namespace weft::self_collision
