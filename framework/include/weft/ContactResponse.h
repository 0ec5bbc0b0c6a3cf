#pragma once
// The response that colliders share: the seed's rule or a contact with restitution and
// Coulomb friction, with the same four parameters on every collider.

#include <weft/ParameterSet.h>
#include <weft/Types.h>

#include <string>

namespace weft {

struct ContactResponse {
    enum class Kind { Seed, Contact };
    Kind kind = Kind::Seed;
    double mu = 0.3;           // Coulomb friction coefficient
    double restitution = 0;    // fraction of the approaching normal speed given back
    double thickness = 0;      // m, distance from the surface at which particles are held

    // Declares response, mu, restitution and thickness in group "Response". seedHelp says
    // what the seed's rule does for this collider.
    void declare(ParameterSet& params, const std::string& seedHelp);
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
