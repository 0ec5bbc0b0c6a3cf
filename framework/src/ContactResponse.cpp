#include <weft/ContactResponse.h>

#include <algorithm>
#include <sstream>

namespace weft {

void ContactResponse::declare(ParameterSet& params, const std::string& stopHelp) {
    params.enumeration("response", kind, {"stop", "contact"}, Kind::Contact)
        .oldSpelling("seed", "stop")
        .group("Response")
        .help("contact: hold particles `thickness` away from the surface, with restitution "
              "and friction; stop (the report's rule): " +
              stopHelp + ".");
    params.real("mu", mu, 0.3)
        .range(0, 10)
        .group("Response")
        .help("Coulomb friction coefficient of the contact response.");
    params.real("restitution", restitution, 0.0)
        .range(0, 1)
        .group("Response")
        .help("Fraction of the approaching normal speed returned as a bounce (contact response).");
    params.real("thickness", thickness, 0.005)
        .min(0)
        .unit("m")
        .group("Response")
        .help("Distance from the surface at which contact holds particles, so that a cloth "
              "lying on the solid does not show it through; greater than 0.");
}

void ContactResponse::check() const {
    if (thickness > 0) return;
    std::ostringstream text;
    text << thickness << " m is no thickness; expected a distance greater than 0 m";
    throw ParameterError("", "thickness", text.str());
}

void respondToContact(Vec3& x, Vec3& v, const Vec3& n, Real mu, Real e, Real dt) {
    const Real vn = v.dot(n);
    if (vn >= Real(0)) return;  // leaving the surface: the projection was all it needed
    const Vec3 vt = v - vn * n;
    const Real dvn = -(Real(1) + e) * vn;
    const Real speed = vt.norm();
    Vec3 dvt = Vec3::Zero();
    if (speed > Real(0)) dvt = -std::min(Real(1), mu * dvn / speed) * vt;
    v += dvn * n + dvt;
    x += dt * dvt;
}

}  // namespace weft
