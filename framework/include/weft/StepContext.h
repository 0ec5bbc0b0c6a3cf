#pragma once
// What a component sees while the Simulation advances the cloth by one (sub)step.

#include <weft/Types.h>

#include <cstdint>
#include <span>

namespace weft {

struct Cloth;
class Force;
class Collider;
class Constraint;

struct StepContext {
    double time = 0;          // simulated seconds at the start of this substep
    Real dt = 0;              // length of this substep, s
    std::int64_t step = 0;    // index of the step being taken (0 for the first)
    int substep = 0;          // index of the substep within the step
    int threads = 1;          // worker threads the component may use

    // The scene's enabled components, in scene order.
    std::span<Force* const> forces;
    std::span<Collider* const> colliders;
    std::span<Constraint* const> constraints;

    // Clears cloth.force and cloth.acceleration, then lets every force accumulate into them.
    // Integrators call this as often as their method needs.
    void computeForces(Cloth& cloth) const;
};

}  // namespace weft
