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

// The forces part by part, each part clearing its forces, adding every force's and
// checking them while its particles are in its thread's cache; then, when `update` is given
// and the forces came out finite, the update of each part once every part's forces are done
// (the forces read the positions and velocities at the edges of the neighbouring parts, the
// update writes them), checked block by block while what it wrote is still in the cache. One
// job: the pool keeps a thread on the same range of pieces in both phases. Returns whether
// the updated state is finite (true without an update).
bool evaluateByParts(const StepContext& context, const PartwiseForces& partwise, Cloth& cloth,
                     const RangeBody* update) {
    const std::size_t n = cloth.particleCount();
    const int parts = partCount(context.threads, n, kParticleLoopGrain);
    partwise.prepare(context, cloth, parts);
    std::atomic<bool> forcesFinite{cloth.acceleration.allFinite()};
    std::atomic<bool> stateFinite{true};
    const auto run = [&](std::size_t phase, std::size_t part, std::size_t) {
        const auto [begin, end] = partRange(n, kParticleLoopGrain, parts, int(part));
        if (phase == 0) {
            FailureUnlessDone record{forcesFinite};
            record.done = partwise.addToPart(context, cloth, int(part), begin, end);
            return;
        }
        if (!forcesFinite.load(std::memory_order_relaxed)) return;
        bool finite = true;
        for (std::size_t first = begin; first < end; first += kUpdateBlock) {
            const std::size_t last = std::min(end, first + kUpdateBlock);
            (*update)(first, last);
            finite = finite && detail::allFinite(cloth.x, first, last) &&
                     detail::allFinite(cloth.v, first, last);
        }
        if (!finite) stateFinite.store(false, std::memory_order_relaxed);
    };
    const Phase phases[2] = {{std::size_t(parts), 1}, {std::size_t(parts), 1}};
    parallelPhases(context.threads, std::span(phases, update ? 2 : 1), run);
    if (!forcesFinite.load()) reportNonFiniteForces(context, cloth);
    return stateFinite.load();
}

// The forces one after the other, each with its own loops, for a scene with a force that
// does not take the PartwiseForce role.
void evaluateForceByForce(const StepContext& context, Cloth& cloth) {
    // Cleared on the step's threads, each the particles it works on through the step: a
    // serial clear would pull every thread's forces into one core's cache, and back.
    Vec3* force = cloth.force.data();
    parallelFor(
        context.threads, cloth.particleCount(),
        [force](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) force[p].setZero();
        },
        kParticleLoopGrain);
    cloth.acceleration.setZero();
    for (Force* f : context.forces)
        detail::runGuarded(*f, "addForces", context.step, context.time,
                           [&] { f->addForces(context, cloth); });
    if (!cloth.acceleration.allFinite() || !detail::allFinite(cloth.force, context.threads))
        reportNonFiniteForces(context, cloth);
}

}  // namespace

void StepContext::computeForces(Cloth& cloth) const {
    const PartwiseForces partwise(forces);
    if (partwise.all)
        evaluateByParts(*this, partwise, cloth, nullptr);
    else
        evaluateForceByForce(*this, cloth);
}

void StepContext::integrateParticles(Cloth& cloth, const RangeBody& update) const {
    const PartwiseForces partwise(forces);
    if (!partwise.all) {
        evaluateForceByForce(*this, cloth);
        parallelFor(threads, cloth.particleCount(), update, kParticleLoopGrain);
        return;
    }
    const bool finite = evaluateByParts(*this, partwise, cloth, &update);
    if (trace) trace->stateChecked = finite;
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
