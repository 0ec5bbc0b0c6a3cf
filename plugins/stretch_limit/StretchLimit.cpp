#include "StretchLimit.h"

#include <cmath>

namespace weft::stretch_limit {

StretchLimit::StretchLimit() {
    params()
        .real("max_strain", maxStrain_, 0.1)
        .range(0.0, 10.0)
        .group("Stretch limit")
        .help("Springs are kept at most (1 + max_strain) times their rest length (Provot's 10 % "
              "by default).");
    params()
        .integer("iterations", iterations_, 10)
        .range(1, 1000)
        .group("Stretch limit")
        .help("Most sweeps over the springs per substep; sweeping stops as soon as none is too "
              "long.");
    params()
        .enumeration("kinds", kinds_, {"all", "structural"}, Kinds::All)
        .group("Stretch limit")
        .help("Which springs are limited: all of them, or the structural ones only.");
}

void StretchLimit::project(const StepContext& context, Cloth& cloth) {
    SpringArrays& springs = cloth.springs;
    const Real limit = static_cast<Real>(1.0 + maxStrain_);
    const Real invH = context.dt > Real(0) ? Real(1) / context.dt : Real(0);
    const bool structuralOnly = kinds_ == Kinds::Structural;
    std::vector<Vec3>& x = cloth.x;
    std::vector<Vec3>& v = cloth.v;
    const std::vector<Real>& w = cloth.invMass;
    lastSweeps_ = 0;
    for (int sweep = 0; sweep < iterations_; ++sweep) {
        bool moved = false;
        for (std::size_t s = 0; s < springs.size(); ++s) {
            if (structuralOnly && springs.kind[s] != SpringKind::Structural) continue;
            const Index a = springs.i[s], b = springs.j[s];
            const Real wSum = w[a] + w[b];
            if (wSum == Real(0)) continue;
            const Vec3 delta = x[b] - x[a];
            const Real longest = limit * springs.restLength[s];
            // Squared lengths first: most springs are within the bound, and need no root.
            const Real squared = delta.squaredNorm();
            if (squared <= longest * longest) continue;
            const Real length = std::sqrt(squared);
            // Ends moved toward each other by (length - longest), shared by inverse mass.
            const Vec3 shortening = delta * ((length - longest) / (length * wSum));
            const Vec3 da = w[a] * shortening, db = -w[b] * shortening;
            x[a] += da;
            x[b] += db;
            v[a] += invH * da;
            v[b] += invH * db;
            moved = true;
        }
        if (!moved) break;
        lastSweeps_ = sweep + 1;
    }
}

}  // namespace weft::stretch_limit
