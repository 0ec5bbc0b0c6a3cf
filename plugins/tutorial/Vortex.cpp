#include "Vortex.h"

#include <weft/Cloth.h>

#include <cmath>
#include <string>

namespace tutorial {

using weft::Real;
using weft::Vec3;
using weft::Vec3d;

Vortex::Vortex() {
    // Each declaration binds a member, stores the default into it and describes the value
    // once for YAML, --set, `weft plugins` and the editor's panel.
    params()
        .vec3("center", center_, Vec3d(0, 0, 0))
        .unit("m")
        .group("Vortex")
        .help("A point on the axis the air turns about.");
    params()
        .vec3("axis", axis_, Vec3d(0, 1, 0))
        .group("Vortex")
        .help("Direction of the axis; the air turns anticlockwise about it (right-hand rule) "
              "for a positive strength. Normalised; must not be zero.");
    params()
        .real("strength", strength_, 0.005)
        .range(-10, 10)
        .unit("N")
        .group("Vortex")
        .help("Tangential force on each free particle at the core radius; negative turns the "
              "other way.");
    params()
        .real("radius", radius_, 0.5)
        .range(1e-3, 1e3)
        .unit("m")
        .group("Profile")
        .help("Core radius R of the profile: where a Rankine vortex is strongest.");
    params()
        .enumeration("profile", profile_, {"rankine", "solid", "constant"}, Profile::Rankine)
        .group("Profile")
        .help("How the force varies with the distance rho from the axis: rankine grows as "
              "rho / R up to R and falls as R / rho beyond; solid grows as rho / R; constant "
              "is the same everywhere.");
    params()
        .real("falloff", falloff_, 0.0)
        .range(0, 1e3)
        .unit("m")
        .group("Profile")
        .help("Distance along the axis from the centre over which the force fades by a "
              "factor e, exp(-|z| / falloff); 0 keeps it the same along the whole axis.");
    params()
        .boolean("sink", sink_, false)
        .group("Profile")
        .help("Also pull particles towards the axis with a force of the same size (a "
              "draining vortex).");

    // An action is a button in the editor and a verb for scene events (`do: vortex.reverse`).
    // It writes through params().set() so that the value is checked and panels see it change.
    addAction(weft::Action{"reverse",
                           "Turns the air the other way (negates strength).",
                           {},
                           [this](weft::ActionContext&, const weft::ActionArgs&) {
                               params().set("strength", -strength_);
                           }});
}

Vec3d Vortex::unitAxis() const {
    const double length = axis_.norm();
    if (!(length > 0)) {
        throw weft::ParameterError(name(), "axis",
                                   "[0, 0, 0] has no direction; expected a "
                                   "non-zero vector along the vortex axis");
    }
    return axis_ / length;
}

void Vortex::attach(weft::Cloth&) { (void)unitAxis(); }

void Vortex::addForces(const weft::StepContext&, weft::Cloth& cloth) {
    // Everything that does not depend on the particle is worked out once, in float like the
    // cloth's arrays; the loop then reads the arrays directly (no call per particle).
    const Vec3 a = unitAxis().cast<Real>();
    const Vec3 c = center_.cast<Real>();
    const Real s = static_cast<Real>(strength_);
    const Real R = static_cast<Real>(radius_);
    const Real inverseFalloff = falloff_ > 0 ? static_cast<Real>(1 / falloff_) : Real(0);
    const Real pull = sink_ ? Real(1) : Real(0);
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p) {
        if (cloth.invMass[p] == Real(0)) continue;  // pinned: forces never move it
        const Vec3 r = cloth.x[p] - c;
        const Real z = r.dot(a);
        const Vec3 q = r - z * a;
        const Real rho = q.norm();
        if (!(rho > Real(0))) continue;
        Real size = s;
        switch (profile_) {
        case Profile::Rankine: size *= rho <= R ? rho / R : R / rho; break;
        case Profile::Solid: size *= rho / R; break;
        case Profile::Constant: break;
        }
        if (inverseFalloff > 0) size *= std::exp(-std::abs(z) * inverseFalloff);
        cloth.force[p] += (size / rho) * (a.cross(q) - pull * q);
    }
}

void Vortex::addOverlay(const weft::Cloth&, weft::OverlayShapes& shapes) const {
    const double length = axis_.norm();
    if (!(length > 0)) return;  // attach() reports it; nothing to draw
    const Vec3 a = (axis_ / length).cast<Real>();
    const Vec3 c = center_.cast<Real>();
    const Real R = static_cast<Real>(radius_);
    const Vec3 axisColor(0.95f, 0.75f, 0.2f), turnColor(0.95f, 0.55f, 0.15f);
    shapes.arrows.push_back({c - 2 * R * a, c + 2 * R * a, axisColor});

    // Eight arrows around the core radius, each along the force's direction there
    // (a × q for a positive strength, the other way for a negative one).
    const Vec3 u = a.unitOrthogonal(), w = a.cross(u);
    const Real turn = strength_ < 0 ? Real(-1) : Real(1);
    constexpr int kArrows = 8;
    const Real step = Real(2 * 3.14159265358979) / kArrows;
    for (int k = 0; k < kArrows; ++k) {
        const Real angle = step * Real(k);
        const Vec3 q = R * (std::cos(angle) * u + std::sin(angle) * w);
        const Vec3 along = turn * a.cross(q).normalized() * (Real(0.6) * step * R);
        shapes.arrows.push_back({c + q, c + q + along, turnColor});
    }
}

}  // namespace tutorial
