#pragma once
// What a component sees while the Simulation advances the cloth by one (sub)step.

#include <weft/Parallel.h>
#include <weft/Types.h>

#include <cstdint>
#include <span>

namespace weft {

struct Cloth;
class Force;
class Collider;
class Constraint;
class Component;

struct StepContext {
    double time = 0;        // simulated seconds at the start of this substep
    Real dt = 0;            // length of this substep, s
    std::int64_t step = 0;  // index of the step being taken (0 for the first)
    int substep = 0;        // index of the substep within the step
    int threads = 1;        // worker threads the component may use

    // Every particle's position at the start of this substep, as the Simulation saw it
    // before the integrator moved anything: the start of each particle's straight path to
    // where it is now, for continuous collision detection. The Simulation keeps them only
    // when the substep has an enabled collider, the only kind of component that reads them;
    // empty too when a caller drives one stage without a Simulation (a test), and a collider
    // then has no path to look along.
    std::span<const Vec3> startPositions;

    // The scene's enabled components, in scene order; the colliders that keep the cloth
    // apart from itself (Collider::keepsClothApartFromItself) after the others.
    std::span<Force* const> forces;
    std::span<Collider* const> colliders;
    std::span<Constraint* const> constraints;

    // The stages of a substep that an integrator runs, each guarded: an exception from a
    // component, or a non-finite force, becomes a SimulationError naming the component, the
    // call and the step, whichever integrator made the call.
    //
    // Clears cloth.force and cloth.acceleration, then lets every force accumulate into them.
    // Integrators call this as often as their method needs.
    void computeForces(Cloth& cloth) const;
    // computeForces, then `update` over the particles' parts (parallelFor's with
    // kParticleLoopGrain), each part as consecutive ranges [begin, end) that cover it, then
    // the check that the new positions and velocities are finite. The last stage of a
    // substep for an integrator that moves each particle by its own force alone (the
    // explicit methods), which writes positions and velocities only in `update`, only of
    // [begin, end). When every enabled force takes the PartwiseForce role,
    // all of it is one parallel job whose threads wait for each other once, between the
    // forces and the update, where separate loops would fork and join five times; the
    // Simulation then leaves out its own check of the state unless a constraint or a
    // collider writes it afterwards. `update` runs only once the forces are found finite.
    void integrateParticles(Cloth& cloth, const RangeBody& update) const;
    // Every constraint's project(), in scene order. The Simulation runs this and
    // resolveCollisions() after the integrator's step(); a solver that needs them inside its
    // iterations (position based dynamics) calls them itself, and the Simulation then leaves
    // out what the solver ran in that substep.
    void projectConstraints(Cloth& cloth) const;
    // Every collider's resolve(), in scene order.
    void resolveCollisions(Cloth& cloth) const;

    // What ran in this substep, for the Simulation's order and its failure messages.
    struct Trace {
        bool projected = false;           // projectConstraints() ran
        bool resolved = false;            // resolveCollisions() ran
        const Component* last = nullptr;  // the last constraint or collider called
        // integrateParticles() found the state finite, and no component has written it since
        bool stateChecked = false;
    };
    Trace* trace = nullptr;  // set by the Simulation; may be null (a test driving one stage)
};

}  // namespace weft
