#pragma once
// Air on each triangle of the cloth: two-sided drag and lift against the velocity of the air
// at the triangle's centroid (TriangleAirForce.h for the law, WindField.h for the air), each
// triangle's force split equally over its three corners, none to a pinned one. Unlike the
// report's `wind`, which pushes every particle by the same newtons, the air pushes a face
// that meets it and lets one edge-on to it pass, and a cloth moving with the air feels
// nothing.
//
// Per-triangle forces are worked out in parallel into an array, then added to the corners
// in triangle order by one thread: the sums, and so the result, are the same bits for any
// thread count.
//
// For implicit_euler the drag gives its derivative with respect to the corners' velocities:
// the triangle's force depends on their mean, so d f_a / d v_b = D / 9 for every pair of
// corners, with D the derivative at a fixed angle of attack of TriangleAirForce.h; that is
// D / 3 on each corner plus a pair term D / 9 along each edge in ForceJacobian's form. The
// dependence on positions (the turn of the normal, the change of area, the air's velocity
// at a moving centroid) and the lift count as constant over a step.
//
// Roles: Overlay (arrows of the air's velocity on a lattice around the cloth, at the time of
// the last step) and AirFlow (the field itself, for anyone who samples it).

#include "TriangleAirForce.h"
#include "WindField.h"

#include <weft/AirFlow.h>
#include <weft/Force.h>
#include <weft/Overlay.h>

#include <vector>

namespace weft::aerodynamics {

class Aerodynamics final : public Force, public Overlay, public AirFlow {
public:
    Aerodynamics();

    void attach(Cloth& cloth) override;
    void addForces(const StepContext& context, Cloth& cloth) override;
    bool addJacobians(const StepContext& context, const Cloth& cloth,
                      ForceJacobian& jacobian) const override;
    void addOverlay(const Cloth& cloth, OverlayShapes& shapes) const override;
    Vec3d airVelocity(const Vec3d& x, double t) const override;

private:
    WindSettings windSettings() const;
    AirCoefficients coefficients() const;
    // Triangle t's area normal (twice its area along its normal) and velocity relative to
    // the air at its centroid.
    struct TriangleState {
        Vec3d areaNormal, relativeVelocity;
    };
    static TriangleState triangleState(const Cloth& cloth, std::size_t t,
                                       const WindField::Instant& air);

    double density_ = 1.225;
    double dragCoefficient_ = 1.0;
    double liftCoefficient_ = 0.0;
    Vec3d wind_ = Vec3d::Zero();
    double gustAmplitude_ = 0;
    double gustFrequency_ = 0.5;
    double turbulence_ = 0;
    double turbulenceLength_ = 1;
    double turbulenceTime_ = 2;
    int seed_ = 1;

    double time_ = 0;  // of the last evaluation, for the overlay
    // The field of the parameters as they were at the last evaluation: its modes are drawn
    // again only when a parameter of the air changes.
    WindField field_{WindSettings{}};
    std::vector<Vec3d> triangleForce_;
};

}  // namespace weft::aerodynamics
