#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Parallel.h>
#include <weft/StepContext.h>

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
    for (Force* force : forces) force->addForces(*this, cloth);
}

}  // namespace weft
