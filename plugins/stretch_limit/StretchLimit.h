#pragma once
// Provot's deformation constraint (1995, "Deformation constraints in a mass-spring model to
// describe rigid cloth behavior"): a spring longer than (1 + max_strain) L0 is shortened back
// to that length by moving its ends along it, each by its share of the inverse masses (only
// the free end when the other is pinned; neither when both are). Fixing one spring can
// stretch its neighbours, so the springs are swept up to `iterations` times, until none
// exceeds the bound.
//
// It runs after every substep of the integrator (project()), the step Provot applies it to,
// and before the colliders. The positions it moves carry their velocities along,
// v += dx / h, so that the corrected position is where the corrected velocity leads from the
// previous one (for an integrator that derives velocities from positions, as xpbd does,
// this is what it would find).
//
// Sweeps run spring after spring in index order, one thread: the result does not depend on
// the thread count.

#include <weft/Cloth.h>
#include <weft/Constraint.h>

namespace weft::stretch_limit {

class StretchLimit final : public Constraint {
public:
    enum class Kinds { All, Structural };

    StretchLimit();

    void project(const StepContext& context, Cloth& cloth) override;

    // Sweeps the last project() needed (0 when no spring was too long).
    int lastSweeps() const { return lastSweeps_; }

private:
    double maxStrain_ = 0.1;
    int iterations_ = 10;
    Kinds kinds_ = Kinds::All;
    int lastSweeps_ = 0;
};

}  // namespace weft::stretch_limit
