#pragma once
// The seed's spring force: Hooke along each spring plus damping of the relative velocity
// projected on it. For spring (i, j) with d = (xj - xi) / |xj - xi|,
//     f = (k (|xj - xi| - L0) + c ((vj - vi) . d)) d   on i,   -f on j,
// with k, c and L0 taken per spring from the cloth and scaled by the two parameters.
//
// Computed in one parallel loop over the particles, each thread working on its own part as a
// SpringLayout says: the particles' x and v packed in four-lane records, with the part's halo
// (the other parts' particles that its springs reach); the springs in blocks whose
// arithmetic the compiler vectorises (with an AVX2 version chosen at run time where the
// processor has it), each end's force into its slot; each particle's sum over its slots, in
// increasing spring order. Each value is written by one thread and summed in a fixed order,
// so the forces are bit-identical for any thread count, and identical to adding f and -f
// spring after spring in one loop.
//
// It takes the SpringSource role: a solver that treats the springs as constraints (xpbd)
// finds them, and the two scales, through it; and the PartwiseForce role, its loop's parts
// being the step's particle parts: an explicit integrator's step then runs in one job.

#include "SpringLayout.h"

#include <weft/Force.h>
#include <weft/PartwiseForce.h>
#include <weft/SpringSource.h>

#include <vector>

namespace weft::springs {

class SpringForce : public Force, public SpringSource, public PartwiseForce {
public:
    SpringForce();

    void attach(Cloth& cloth) override;
    void addForces(const StepContext& context, Cloth& cloth) override;
    // PartwiseForce: the layout for this many parts; then a part packs its particles,
    // computes its springs and sums its particles' forces.
    void prepareParts(const StepContext& context, Cloth& cloth, int parts) override;
    void addPartForces(const StepContext& context, Cloth& cloth, int part, std::size_t begin,
                       std::size_t end) override;
    // Sum of 1/2 k (l - L0)^2 with the scaled stiffness, J.
    std::optional<double> potentialEnergy(const Cloth& cloth) const override;
    // One pair block per spring (weft/SpringJacobians.h).
    bool addJacobians(const StepContext& context, const Cloth& cloth,
                      ForceJacobian& jacobian) const override;

    double stiffnessScale() const override { return stiffnessScale_; }
    double dampingScale() const override { return dampingScale_; }

    // Four single-precision lanes; arithmetic on them is lane by lane, the same additions
    // and subtractions as on three scalars.
    using Lanes = Real __attribute__((vector_size(16)));
    // A particle's position and velocity, each padded to four lanes.
    struct alignas(32) ParticleState {
        Lanes x, v;
    };

private:
    double stiffnessScale_ = 1;
    double dampingScale_ = 1;
    SpringLayout layout_;
    // The packed particles (the cloth's, then each part's halo) and each spring end's force,
    // as SpringLayout places them.
    std::vector<ParticleState> state_;
    std::vector<Lanes> slots_;
};

}  // namespace weft::springs
