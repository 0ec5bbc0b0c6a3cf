#include "Xpbd.h"

#include "ParticleSteps.h"

#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Parallel.h>
#include <weft/Roles.h>
#include <weft/SpringSource.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace weft::xpbd {

namespace {

constexpr std::size_t L = SpringChains::kLanes;
// Chunks of batches of chains that the threads claim: one batch, a few microseconds of work,
// so that a thread that finishes early finds more to do.
constexpr std::size_t kBatchChunk = 1;
// Chunks of particles: about this many, and a whole number of them in region 0
// (SpringChains.h), so that the loops over particles split the cloth where the sweep does.
constexpr std::size_t kParticleChunk = 1024;

std::size_t particleChunk(std::size_t boundary, std::size_t n) {
    if (boundary >= n) return kParticleChunk;
    std::size_t parts = 1;
    while (boundary % (2 * parts) == 0 && boundary / (2 * parts) >= kParticleChunk) parts *= 2;
    return boundary / parts;
}
// Springs per chunk when comparing their constants with the constraints' sources.
constexpr std::size_t kCompareChunk = 16384;

}  // namespace

Xpbd::Xpbd() : Integrator(1.0 / 60.0, 0.1, 10) {
    params()
        .integer("iterations", iterations_, 1)
        .range(1, 1000)
        .group("Solver")
        .help("Constraint iterations per substep. More substeps converge better than more "
              "iterations at the same cost (small steps).");
    params()
        .real("damping_rate", dampingRate_, 0.0)
        .range(0.0, 1e6)
        .unit("1/s")
        .group("Damping")
        .help("Velocities decay as exp(-damping_rate t), as in still air; the springs' own "
              "damping acts along each spring besides.");
    params()
        .boolean("tethers", useTethers_, true)
        .group("Solver")
        .help("Keeps every particle within its rest distance of the two nearest pins (long-range "
              "attachments), so that a hanging cloth does not stretch at its pins.");
}

void Xpbd::attach(Cloth& cloth) {
    builtFor_ = std::numeric_limits<std::uint64_t>::max();
    prepare(cloth, 1.0, 1.0, true, 1);
    previous_.assign(cloth.particleCount(), Vec3::Zero());
}

void Xpbd::prepare(const Cloth& cloth, double stiffnessScale, double dampingScale, bool checkValues,
                   int threads) {
    const SpringArrays& springs = cloth.springs;
    bool changed = false;
    if (builtFor_ != springs.topologyRevision() || builtParticles_ != cloth.particleCount() ||
        builtSprings_ != springs.size()) {
        chains_.build(cloth);
        sweep_.prepare(chains_);
        particleChunk_ = particleChunk(chains_.regionBoundary(), cloth.particleCount());
        builtFor_ = springs.topologyRevision();
        builtParticles_ = cloth.particleCount();
        builtSprings_ = springs.size();
        changed = true;
    }
    // Rest lengths, stiffness and damping may change without a new topology, and the scales
    // between any two steps (never within one): compared at each step's first substep with
    // the values the constraints were made from.
    if (!changed &&
        !(checkValues && (stiffnessScale != stiffnessScale_ || dampingScale != dampingScale_ ||
                          !sameSources(springs, threads))))
        return;
    stiffnessScale_ = stiffnessScale;
    dampingScale_ = dampingScale;
    restSource_ = springs.restLength;
    stiffnessSource_ = springs.stiffness;
    dampingSource_ = springs.damping;
    const std::vector<std::int32_t>& slots = chains_.springs();
    const std::size_t count = slots.size();
    rest_.resize(count);
    compliance_.resize(count);
    damping_.resize(count);
    lambda_.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
        const std::int32_t s = slots[k];
        const double stiffness =
            s == SpringChains::kNone ? 0.0 : stiffnessScale * double(springs.stiffness[s]);
        // No spring, or one scaled to zero stiffness: no constraint, infinite compliance.
        if (!(stiffness > 0)) {
            rest_[k] = 0;
            compliance_[k] = std::numeric_limits<Real>::infinity();
            damping_[k] = 0;
            continue;
        }
        rest_[k] = springs.restLength[s];
        compliance_[k] = static_cast<Real>(1.0 / stiffness);
        damping_[k] = static_cast<Real>(dampingScale * double(springs.damping[s]));
    }
}

bool Xpbd::sameSources(const SpringArrays& springs, int threads) const {
    const std::size_t m = springs.size();
    if (restSource_.size() != m || stiffnessSource_.size() != m || dampingSource_.size() != m)
        return false;
    // Compared on the step's threads: three arrays of a float per spring, every step.
    std::atomic<bool> same{true};
    parallelChunks(threads, m, kCompareChunk, [&](std::size_t begin, std::size_t end) {
        const std::size_t bytes = (end - begin) * sizeof(Real);
        if (std::memcmp(&springs.restLength[begin], &restSource_[begin], bytes) != 0 ||
            std::memcmp(&springs.stiffness[begin], &stiffnessSource_[begin], bytes) != 0 ||
            std::memcmp(&springs.damping[begin], &dampingSource_[begin], bytes) != 0)
            same.store(false, std::memory_order_relaxed);
    });
    return same.load();
}

void Xpbd::predictRange(Real h, Cloth& cloth, std::size_t begin, std::size_t end) {
    const Vec3 g = cloth.acceleration;
    const std::vector<Real>& w = cloth.invMass;
    if (ownVelocityDerivative_.empty()) {
        predictParticles(h, g, w.data(), cloth.force.data(), cloth.x.data(), cloth.v.data(),
                         previous_.data(), begin, end);
        return;
    }
    for (std::size_t p = begin; p < end; ++p) {
        previous_[p] = cloth.x[p];
        // A pinned particle has no motion of its own; pins move it in project().
        if (w[p] == Real(0)) {
            cloth.v[p].setZero();
            continue;
        }
        Vec3 dv = h * (w[p] * cloth.force[p] + g);
        // Linearly implicit in the particle's own velocity: f(v') = f(v) + D (v' - v).
        const Mat3 system = Mat3::Identity() - (h * w[p]) * ownVelocityDerivative_[p];
        // Singular only for a force that grows with the velocity (D > 1 / (h w)): explicit.
        if (std::abs(system.determinant()) > Real(1e-6)) dv = system.inverse() * dv;
        cloth.v[p] += dv;
        cloth.x[p] += h * cloth.v[p];
    }
}

void Xpbd::gatherOwnVelocityDerivatives(const StepContext& context, const Cloth& cloth) {
    jacobian_.clear();
    jacobian_.definite = false;
    for (const Force* force : forces_) force->addJacobians(context, cloth, jacobian_);
    ownVelocityDerivative_.clear();
    if (jacobian_.blocks.empty() && jacobian_.pairs.empty()) return;
    ownVelocityDerivative_.assign(cloth.particleCount(), Mat3::Zero());
    for (const ForceJacobian::Block& b : jacobian_.blocks) ownVelocityDerivative_[b.p] += b.dfdv;
    // A pair's derivative D = df_i/dv_j stands for df_i/dv_i = df_j/dv_j = -D.
    for (const ForceJacobian::Pair& pair : jacobian_.pairs) {
        ownVelocityDerivative_[pair.i] -= pair.dfdv;
        ownVelocityDerivative_[pair.j] -= pair.dfdv;
    }
}

void Xpbd::velocitiesRange(Real h, Cloth& cloth, std::size_t begin, std::size_t end) const {
    // In double: exp(-r h) differs from 1 by less than float epsilon for small substeps.
    const Real keep = static_cast<Real>(std::exp(-dampingRate_ * double(h)));
    velocitiesFromMotion((Real(1) / h) * keep, cloth.invMass.data(), cloth.x.data(),
                         previous_.data(), cloth.v.data(), begin, end);
}

void Xpbd::sweep(const StepContext& context, Cloth& cloth, bool predict, bool velocities) {
    const Real h = context.dt;
    const std::size_t n = cloth.particleCount();
    const bool tethers = useTethers_ && tethers_.active();
    // The pinned anchors do not move in the prediction: their lines can be measured first.
    if (tethers) tethers_.measureAxes(cloth);
    // Each stage reads what the one before wrote, anywhere in the cloth: each is a phase.
    phases_.clear();
    stages_.clear();
    const auto add = [&](Stage stage, Phase phase) {
        if (phase.count == 0) return;
        stages_.push_back(stage);
        phases_.push_back(phase);
    };
    // The tethers of a chunk's particles follow their prediction in the same phase: they read
    // only the chunk's own positions and the anchors', which the prediction leaves in place
    // (pinned), so one wait between the threads is saved, and where the tethers' work is
    // uneven (the particles near the pins reach the end of theirs) the two stages' uneven
    // parts partly even each other out.
    if (predict)
        add({Stage::Predict}, {n, particleChunk_});
    else if (tethers)
        add({Stage::Tethers}, {n, particleChunk_});
    for (std::size_t g = 0; g < chains_.groupCount(); ++g) {
        add({Stage::FirstPhase, g}, {ChainSweep::firstPhasePieces(chains_, g), kBatchChunk});
        add({Stage::SecondPhase, g}, {ChainSweep::secondPhasePieces(chains_, g), kBatchChunk});
    }
    if (velocities) add({Stage::Velocities}, {n, particleChunk_});
    const ChainConstants constants{compliance_.data(), damping_.data(), rest_.data(),
                                   lambda_.data()};
    const ChainState state{cloth.x, previous_, cloth.invMass};
    parallelPhases(
        context.threads, phases_, [&](std::size_t phase, std::size_t begin, std::size_t end) {
            const Stage stage = stages_[phase];
            for (std::size_t k = begin; k < end; ++k) {
                if (stage.kind == Stage::FirstPhase)
                    sweep_.solveFirst(chains_, stage.group, k, constants, h, predict, state);
                else if (stage.kind == Stage::SecondPhase)
                    sweep_.solveSecond(chains_, stage.group, k, constants, state);
            }
            if (stage.kind == Stage::Predict) predictRange(h, cloth, begin, end);
            if (stage.kind == Stage::Velocities) velocitiesRange(h, cloth, begin, end);
            if (tethers && (stage.kind == Stage::Predict || stage.kind == Stage::Tethers))
                tethers_.projectRange(cloth, begin, end);
        });
}

void Xpbd::step(const StepContext& context, Cloth& cloth) {
    // The spring sources are replaced by the constraints, with their scales; every other
    // force is applied as it is.
    forces_.clear();
    double stiffnessScale = 0, dampingScale = 0;
    for (Force* force : context.forces) {
        if (const SpringSource* springs = roleOf<SpringSource>(*force)) {
            stiffnessScale += springs->stiffnessScale();
            dampingScale += springs->dampingScale();
        } else {
            forces_.push_back(force);
        }
    }
    prepare(cloth, stiffnessScale, dampingScale, context.substep == 0, context.threads);
    if (previous_.size() != cloth.particleCount()) previous_.resize(cloth.particleCount());

    StepContext external = context;
    external.forces = forces_;
    external.computeForces(cloth);
    gatherOwnVelocityDerivatives(external, cloth);

    if (useTethers_) tethers_.update(cloth);
    // The velocities follow the last iteration's constraints: in its sweep's job, one fork
    // and join fewer, when no constraint has anything to project (pins that stay put).
    const bool constraintsIdle =
        std::none_of(context.constraints.begin(), context.constraints.end(),
                     [](const Constraint* c) { return c->projectsAnything(); });
    for (int it = 0; it < iterations_; ++it) {
        const bool last = it + 1 == iterations_;
        sweep(context, cloth, it == 0, last && constraintsIdle);
        context.projectConstraints(cloth);
    }
    if (!constraintsIdle)
        parallelChunks(context.threads, cloth.particleCount(), particleChunk_,
                       [&](std::size_t begin, std::size_t end) {
                           velocitiesRange(context.dt, cloth, begin, end);
                       });

    context.resolveCollisions(cloth);
}

}  // namespace weft::xpbd
