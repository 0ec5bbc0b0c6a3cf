#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Parallel.h>
#include <weft/StepContext.h>

#include "StepGuard.h"

namespace weft {

void StepContext::computeForces(Cloth& cloth) const {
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
    if (cloth.acceleration.allFinite() && detail::allFinite(cloth.force, threads)) return;

    // Caught here, before the integrator spreads it into positions and velocities. To name
    // the force, the forces run again one at a time on the same state (they read positions
    // and velocities and write only forces), each checked after it ran.
    auto failure = [&](const std::string& who, const std::string& type) {
        std::string what;
        if (const auto p = detail::firstNonFinite(cloth.force))
            what = "the force on particle " + std::to_string(*p) +
                   " non-finite: " + detail::vectorText(cloth.force[*p]);
        else
            what = "the uniform acceleration non-finite: " + detail::vectorText(cloth.acceleration);
        return SimulationError(detail::stepText(step, time) + ": " + who + " made " + what, type);
    };
    for (Vec3& f : cloth.force) f.setZero();
    cloth.acceleration.setZero();
    for (Force* each : forces) {
        detail::runGuarded(*each, "addForces", step, time, [&] { each->addForces(*this, cloth); });
        if (!cloth.acceleration.allFinite() || detail::firstNonFinite(cloth.force))
            throw failure(detail::componentText(*each), each->type());
    }
    throw failure("the forces together", {});
}

void StepContext::projectConstraints(Cloth& cloth) const {
    for (Constraint* constraint : constraints) {
        detail::runGuarded(*constraint, "project", step, time,
                           [&] { constraint->project(*this, cloth); });
        if (trace) trace->last = constraint;
    }
    if (trace) trace->projected = true;
}

void StepContext::resolveCollisions(Cloth& cloth) const {
    for (Collider* collider : colliders) {
        detail::runGuarded(*collider, "resolve", step, time,
                           [&] { collider->resolve(*this, cloth); });
        if (trace) trace->last = collider;
    }
    if (trace) trace->resolved = true;
}

}  // namespace weft
