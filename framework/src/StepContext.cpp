#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Parallel.h>
#include <weft/PartwiseForce.h>
#include <weft/Roles.h>
#include <weft/StepContext.h>

#include "StepGuard.h"

#include <algorithm>
#include <array>
#include <atomic>

namespace weft {

namespace {

// integrateParticles' update runs on blocks of this many particles of a part, each checked
// after its update while its positions and velocities (6 KB) are in the first-level cache.
constexpr std::size_t kUpdateBlock = 256;

// The most forces that the parts' job takes without an allocation; a scene with more
// evaluates them force by force.
constexpr std::size_t kMostPartwiseForces = 16;

// The enabled forces with their PartwiseForce roles, when every one of them takes it.
struct PartwiseForces {
    std::array<Force*, kMostPartwiseForces> force{};
    std::array<PartwiseForce*, kMostPartwiseForces> role{};
    std::size_t count = 0;
    bool all = false;

    explicit PartwiseForces(std::span<Force* const> forces) {
        if (forces.size() > kMostPartwiseForces) return;
        for (Force* f : forces) {
            PartwiseForce* r = roleOf<PartwiseForce>(*f);
            if (!r) return;
            force[count] = f;
            role[count++] = r;
        }
        all = true;
    }

    // Clears cloth.acceleration and lets every force prepare for `parts` parts.
    void prepare(const StepContext& context, Cloth& cloth, int parts) const {
        cloth.acceleration.setZero();
        for (std::size_t k = 0; k < count; ++k)
            detail::runGuarded(*force[k], "addForces", context.step, context.time,
                               [&] { role[k]->prepareParts(context, cloth, parts); });
    }

    // Clears part `part`'s forces, lets every force add to them and returns whether they
    // came out finite.
    bool addToPart(const StepContext& context, Cloth& cloth, int part, std::size_t begin,
                   std::size_t end) const {
        for (std::size_t p = begin; p < end; ++p) cloth.force[p].setZero();
        for (std::size_t k = 0; k < count; ++k)
            detail::runGuarded(*force[k], "addForces", context.step, context.time,
                               [&] { role[k]->addPartForces(context, cloth, part, begin, end); });
        return detail::allFinite(cloth.force, begin, end);
    }
};

// Clears `flag` when destroyed before `done` was set: a part that threw counts as failed.
struct FailureUnlessDone {
    std::atomic<bool>& flag;
    bool done = false;
    ~FailureUnlessDone() {
        if (!done) flag.store(false, std::memory_order_relaxed);
    }
};

[[noreturn]] void reportNonFiniteForces(const StepContext& context, Cloth& cloth) {
    // Caught before the integrator spreads it into positions and velocities. To name the
    // force, the forces run again one at a time on the same state (they read positions and
    // velocities and write only forces), each checked after it ran.
    auto failure = [&](const std::string& who, const std::string& type) {
        std::string what;
        if (const auto p = detail::firstNonFinite(cloth.force))
            what = "the force on particle " + std::to_string(*p) +
                   " non-finite: " + detail::vectorText(cloth.force[*p]);
        else
            what = "the uniform acceleration non-finite: " + detail::vectorText(cloth.acceleration);
        return SimulationError(detail::stepText(context.step, context.time) + ": " + who +
                                   " made " + what,
                               type);
    };
    for (Vec3& f : cloth.force) f.setZero();
    cloth.acceleration.setZero();
    for (Force* each : context.forces) {
        detail::runGuarded(*each, "addForces", context.step, context.time,
                           [&] { each->addForces(context, cloth); });
        if (!cloth.acceleration.allFinite() || detail::firstNonFinite(cloth.force))
            throw failure(detail::componentText(*each), each->type());
    }
    throw failure("the forces together", {});
}

}  // namespace

void StepContext::computeForces(Cloth& cloth) const {
    const PartwiseForces partwise(forces);
    if (partwise.all) {
        // One loop: each part clears its forces, adds every force's and checks them while
        // its particles are in its thread's cache.
        const std::size_t n = cloth.particleCount();
        const int parts = partCount(threads, n, kParticleLoopGrain);
        partwise.prepare(*this, cloth, parts);
        std::atomic<bool> finite{true};
        const Phase phase[1] = {{std::size_t(parts), 1}};
        parallelPhases(threads, phase, [&](std::size_t, std::size_t part, std::size_t) {
            const auto [begin, end] = partRange(n, kParticleLoopGrain, parts, int(part));
            if (!partwise.addToPart(*this, cloth, int(part), begin, end))
                finite.store(false, std::memory_order_relaxed);
        });
        if (!finite.load() || !cloth.acceleration.allFinite()) reportNonFiniteForces(*this, cloth);
        return;
    }
    // Cleared on the step's threads, each the particles it works on through the step: a
    // serial clear would pull every thread's forces into one core's cache, and back.
    Vec3* force = cloth.force.data();
    parallelFor(
        threads, cloth.particleCount(),
        [force](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) force[p].setZero();
        },
        kParticleLoopGrain);
    cloth.acceleration.setZero();
    for (Force* force : forces)
        detail::runGuarded(*force, "addForces", step, time,
                           [&] { force->addForces(*this, cloth); });
    if (!cloth.acceleration.allFinite() || !detail::allFinite(cloth.force, threads))
        reportNonFiniteForces(*this, cloth);
}

void StepContext::integrateParticles(Cloth& cloth, const RangeBody& update) const {
    const PartwiseForces partwise(forces);
    const std::size_t n = cloth.particleCount();
    if (!partwise.all) {
        computeForces(cloth);
        parallelFor(threads, n, update, kParticleLoopGrain);
        return;
    }
    const int parts = partCount(threads, n, kParticleLoopGrain);
    partwise.prepare(*this, cloth, parts);
    // Two phases of one job, each part run by the same thread in both (the pool keeps a
    // thread on its range of pieces): the forces, which read the positions and velocities at
    // the edges of the neighbouring parts, then, once every part's forces are done, the
    // update, which writes them.
    std::atomic<bool> forcesFinite{cloth.acceleration.allFinite()};
    std::atomic<bool> stateFinite{true};
    const Phase phases[2] = {{std::size_t(parts), 1}, {std::size_t(parts), 1}};
    parallelPhases(threads, phases, [&](std::size_t phase, std::size_t part, std::size_t) {
        const auto [begin, end] = partRange(n, kParticleLoopGrain, parts, int(part));
        if (phase == 0) {
            FailureUnlessDone record{forcesFinite};
            record.done = partwise.addToPart(*this, cloth, int(part), begin, end);
            return;
        }
        if (!forcesFinite.load(std::memory_order_relaxed)) return;
        // Block by block, each checked while what the update wrote is still in the cache.
        bool finite = true;
        for (std::size_t first = begin; first < end; first += kUpdateBlock) {
            const std::size_t last = std::min(end, first + kUpdateBlock);
            update(first, last);
            finite = finite && detail::allFinite(cloth.x, first, last) &&
                     detail::allFinite(cloth.v, first, last);
        }
        if (!finite) stateFinite.store(false, std::memory_order_relaxed);
    });
    if (!forcesFinite.load()) reportNonFiniteForces(*this, cloth);
    if (trace) trace->stateChecked = stateFinite.load();
}

void StepContext::projectConstraints(Cloth& cloth) const {
    for (Constraint* constraint : constraints) {
        if (!constraint->projectsAnything()) continue;
        detail::runGuarded(*constraint, "project", step, time,
                           [&] { constraint->project(*this, cloth); });
        if (trace) {
            trace->last = constraint;
            trace->stateChecked = false;
        }
    }
    if (trace) trace->projected = true;
}

void StepContext::resolveCollisions(Cloth& cloth) const {
    for (Collider* collider : colliders) {
        detail::runGuarded(*collider, "resolve", step, time,
                           [&] { collider->resolve(*this, cloth); });
        if (trace) {
            trace->last = collider;
            trace->stateChecked = false;
        }
    }
    if (trace) trace->resolved = true;
}

}  // namespace weft
