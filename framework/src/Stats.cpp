#include <weft/Stats.h>

#include "StepGuard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace weft {

ClothStats measure(const Cloth& cloth) {
    ClothStats stats;
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        if (cloth.invMass[p] > 0)
            stats.kineticEnergy += 0.5 * cloth.mass[p] * cloth.v[p].squaredNorm();
    std::size_t structural = 0;
    double sum = 0;
    for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
        if (cloth.springs.kind[s] != SpringKind::Structural) continue;
        const double strain = std::abs(double(cloth.strain(s)));
        stats.maxStrain = std::max(stats.maxStrain, strain);
        sum += strain;
        ++structural;
    }
    stats.meanAbsStrain = structural ? sum / double(structural) : 0.0;
    stats.tornSprings = cloth.removedSprings;
    stats.lowestY = cloth.particleCount() ? std::numeric_limits<double>::infinity() : 0.0;
    for (const Vec3& p : cloth.x) stats.lowestY = std::min(stats.lowestY, double(p.y()));
    return stats;
}

bool isFiniteRange(const Cloth& cloth, std::size_t begin, std::size_t end) {
    end = std::min(end, cloth.particleCount());
    return detail::allFinite(cloth.x, begin, end) && detail::allFinite(cloth.v, begin, end);
}

bool isFinite(const Cloth& cloth, std::string* where) {
    if (isFiniteRange(cloth, 0, cloth.particleCount())) return true;
    auto describe = [&](const char* what, std::size_t p, const Vec3& value) {
        if (!where) return;
        std::ostringstream out;
        out << what << " of particle " << p << " = (" << value.x() << ", " << value.y() << ", "
            << value.z() << ")";
        *where = out.str();
    };
    for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
        if (!cloth.x[p].allFinite()) {
            describe("position", p, cloth.x[p]);
            return false;
        }
        if (!cloth.v[p].allFinite()) {
            describe("velocity", p, cloth.v[p]);
            return false;
        }
    }
    return true;
}

}  // namespace weft
