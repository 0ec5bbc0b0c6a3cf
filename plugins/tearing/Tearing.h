#pragma once
// Tearing, as the seed has it: once a step is complete, a spring stretched past `ratio`
// times its rest length is removed. The triangles that had the torn spring as an edge go
// with it, so that the rendered and exported mesh opens where the cloth broke.

#include <weft/Cloth.h>
#include <weft/Constraint.h>

#include <utility>
#include <vector>

namespace weft::tearing {

class Tearing final : public Constraint {
public:
    // Which springs may tear: every kind, or the structural ones only (shear and bend
    // springs then stay, which keeps a torn cloth from shedding its diagonals first).
    enum class Kinds { All, Structural };

    Tearing();

    // Checks that the ratio is above 1 (at 1 every stretched spring would tear).
    void attach(Cloth& cloth) override;
    void postStep(const StepContext& context, Cloth& cloth) override;

    // Springs torn by the last postStep.
    std::size_t tornLastStep() const { return torn_.size(); }

private:
    double ratio_ = 1.5;
    Kinds kinds_ = Kinds::All;
    std::vector<std::pair<Index, Index>> torn_;  // endpoints, smaller first; reused each step
};

}  // namespace weft::tearing
