#include "ClothInvariants.h"

#include <cmath>
#include <sstream>

namespace weft::fuzz {

std::string clothInvariantProblem(const Cloth& cloth) {
    if (std::string problem = cloth.checkConsistency(); !problem.empty()) return problem;
    std::ostringstream out;
    for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
        if (!cloth.x[p].allFinite() || !cloth.v[p].allFinite() || !cloth.restX[p].allFinite() ||
            !cloth.uv[p].allFinite()) {
            out << "particle " << p << " has a non-finite position, velocity or uv";
            return out.str();
        }
        // Pinned particles (invMass 0) keep their own mass, so it is positive for all.
        if (!(cloth.mass[p] > 0) || !std::isfinite(cloth.mass[p]) ||
            !std::isfinite(cloth.invMass[p]) || cloth.invMass[p] < 0) {
            out << "particle " << p << " has mass " << cloth.mass[p] << " and inverse mass "
                << cloth.invMass[p];
            return out.str();
        }
    }
    const SpringArrays& s = cloth.springs;
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (s.i[k] == s.j[k] || !(s.restLength[k] > 0) || !std::isfinite(s.restLength[k]) ||
            !std::isfinite(s.stiffness[k]) || s.stiffness[k] < 0 || !std::isfinite(s.damping[k]) ||
            s.damping[k] < 0) {
            out << "spring " << k << " (" << s.i[k] << ", " << s.j[k] << ") has rest length "
                << s.restLength[k] << ", stiffness " << s.stiffness[k] << ", damping "
                << s.damping[k];
            return out.str();
        }
    }
    return {};
}

}  // namespace weft::fuzz
