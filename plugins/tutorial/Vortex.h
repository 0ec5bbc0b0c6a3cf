#pragma once
// The tutorial's force (docs/writing-plugins.md): a vortex, wind swirling about an axis.
//
// For a particle at x, with c the centre and a the unit axis, z = (x - c)·a is its height
// along the axis and q = (x - c) - z a its offset from the axis, at distance rho = |q|. The
// force on every free particle is
//     F = strength s(rho) g(z) (a × q - sink q) / rho,
// tangential, anticlockwise about a (right-hand rule) for a positive strength, with
//     rankine:  s = rho / R inside the core radius R and R / rho outside (a Rankine vortex),
//     solid:    s = rho / R (the air turns as one solid body),
//     constant: s = 1,
// and the fade along the axis g = exp(-|z| / falloff), or 1 when falloff is 0. `sink` adds a
// pull towards the axis of the same size, as in a draining vortex. Like the seed's wind it
// is the same force on a particle whatever its mass; on the axis itself (rho = 0) there is
// no direction to turn, and no force.
//
// Besides its kind it takes one role, Overlay: the editor draws its axis and, around the
// core radius, arrows turning the way the air does.

#include <weft/Force.h>
#include <weft/Overlay.h>

namespace tutorial {

class Vortex final : public weft::Force, public weft::Overlay {
public:
    enum class Profile { Rankine, Solid, Constant };

    Vortex();

    // Refuses a zero axis (a ParameterError naming NAME.axis).
    void attach(weft::Cloth& cloth) override;
    void addForces(const weft::StepContext& context, weft::Cloth& cloth) override;
    void addOverlay(const weft::Cloth& cloth, weft::OverlayShapes& shapes) const override;

private:
    weft::Vec3d unitAxis() const;

    weft::Vec3d center_;
    weft::Vec3d axis_;
    double strength_ = 0;
    double radius_ = 0;
    double falloff_ = 0;
    Profile profile_ = Profile::Rankine;
    bool sink_ = false;
};

}  // namespace tutorial
