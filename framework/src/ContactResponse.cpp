#include <weft/ContactResponse.h>

#include <algorithm>

namespace weft {

void ContactResponse::declare(ParameterSet& params, const std::string& stopHelp) {
    params.enumeration("response", kind, {"stop", "contact"}, Kind::Stop)
        .oldSpelling("seed", "stop")
        .group("Response")
        .help("stop: " + stopHelp +
              "; contact: put them back on the surface with restitution and friction.");
    params.real("mu", mu, 0.3)
        .range(0, 10)
        .group("Response")
        .help("Coulomb friction coefficient of the contact response.");
    params.real("restitution", restitution, 0.0)
        .range(0, 1)
        .group("Response")
        .help("Fraction of the approaching normal speed returned as a bounce (contact response).");
    params.real("thickness", thickness, 0.0)
        .min(0)
        .unit("m")
        .group("Response")
        .help("Distance from the surface at which particles are stopped or held.");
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
