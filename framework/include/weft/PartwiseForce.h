#pragma once
// A role for a force that computes the force on each particle from its own part of the
// cloth: the step's particle parts (parallelFor's with kParticleLoopGrain), each written by
// one call. A force taking it lets StepContext::computeForces, and an integrator's
// StepContext::integrateParticles, run the clearing of the forces, every force, their check
// and the integrator's update as the phases of one parallel job, each thread on the same
// particles throughout, where separate loops would each fork and join the threads.
//
// The force's addForces stays its whole evaluation (prepareParts, then addPartForces over
// the parts in a parallel loop), for a caller outside those two.

#include <cstddef>

namespace weft {

struct Cloth;
struct StepContext;

class PartwiseForce {
public:
    virtual ~PartwiseForce();

    // Once per evaluation, on the calling thread, before any part: what the parts share (a
    // layout for this many parts) and any uniform acceleration (cloth.acceleration).
    virtual void prepareParts(const StepContext& context, Cloth& cloth, int parts) = 0;

    // Adds the force on particles [begin, end), part `part` of the `parts` given to
    // prepareParts, into cloth.force[begin, end). Called once for every part, concurrently:
    // it may read positions and velocities anywhere (nothing writes them meanwhile), and
    // writes nothing that another part's call reads or writes.
    virtual void addPartForces(const StepContext& context, Cloth& cloth, int part,
                               std::size_t begin, std::size_t end) = 0;
};

}  // namespace weft
