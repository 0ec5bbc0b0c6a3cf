#pragma once
// Uniform gravity, applied as the seed does: a = f / m + g. It adds g to the cloth's
// acceleration rather than m g to each force, so a particle's mass never enters and
// pinned particles (which integrators do not move) are unaffected. A PartwiseForce whose
// parts have nothing to add: the acceleration is set once, before them.

#include <weft/Force.h>
#include <weft/PartwiseForce.h>

namespace weft::gravity {

class Gravity : public Force, public PartwiseForce {
public:
    Gravity();

    void addForces(const StepContext& context, Cloth& cloth) override;
    void prepareParts(const StepContext& context, Cloth& cloth, int) override {
        addForces(context, cloth);
    }
    void addPartForces(const StepContext&, Cloth&, int, std::size_t, std::size_t) override {}
    // -sum of m g . x over free particles, J (zero at the origin).
    std::optional<double> potentialEnergy(const Cloth& cloth) const override;

    const Vec3d& g() const { return g_; }

private:
    Vec3d g_ = Vec3d(0, -9.81, 0);
};

}  // namespace weft::gravity
