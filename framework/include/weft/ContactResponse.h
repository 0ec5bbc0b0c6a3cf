#pragma once
// The response that colliders share: a contact with thickness, restitution and Coulomb
// friction (the default), or the report's rule (`stop`: a particle that reaches the surface
// itself is stopped there; the thickness is not used), with the same four parameters on every
// collider.

#include <weft/ParameterSet.h>
#include <weft/Types.h>

#include <string>

namespace weft {

struct ContactResponse {
    // Seed is the old name of Stop, kept for the plugins written against it.
    enum class Kind { Stop, Contact, Seed = Stop };
    Kind kind = Kind::Contact;
    double mu = 0.3;           // Coulomb friction coefficient
    double restitution = 0;    // fraction of the approaching normal speed given back
    double thickness = 0.005;  // m, distance from the surface at which contact holds particles

    // Declares response, mu, restitution and thickness in group "Response". stopHelp says
    // what `stop` does for this collider. `response: seed`, the old name of `stop`, still
    // loads, with a note (ParameterSet::notes).
    void declare(ParameterSet& params, const std::string& stopHelp);
    // Throws a ParameterError for a thickness that is not greater than 0 (attach() calls it).
    void check() const;
};

// The contact response of a particle already put back on the surface; n is the outward unit
// normal there. An approaching normal velocity is removed, or reflected by the restitution e;
// friction then takes at most mu times that normal change from the tangential velocity,
// stopping it but never reversing it (Coulomb). The collider runs after the integrator moved
// the particle with the velocity from before the friction, so the friction change is applied
// to that displacement too (as if it had been part of the velocity update, x += dt v): a
// sticking particle does not creep.
void respondToContact(Vec3& x, Vec3& v, const Vec3& n, Real mu, Real e, Real dt);

}  // namespace weft
