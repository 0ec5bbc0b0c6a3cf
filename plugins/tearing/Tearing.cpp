#include "Tearing.h"

#include <algorithm>
#include <string>

namespace weft::tearing {

Tearing::Tearing() {
    params()
        .real("ratio", ratio_, 1.5)
        .min(1.0)
        .group("Tearing")
        .help("A spring longer than this many times its rest length breaks; must exceed 1.");
    params()
        .enumeration("kinds", kinds_, {"all", "structural"}, Kinds::All)
        .group("Tearing")
        .help("Which springs may tear: all of them, or the structural ones only.");
}

void Tearing::attach(Cloth&) {
    if (!(ratio_ > 1.0)) {
        throw ParameterError(name(), "ratio",
                             std::to_string(ratio_) +
                                 " tears every stretched spring; expected a ratio greater than 1");
    }
    torn_.clear();
}

void Tearing::postStep(const StepContext&, Cloth& cloth) {
    torn_.clear();
    SpringArrays& springs = cloth.springs;
    const Real ratio = static_cast<Real>(ratio_);
    const bool structuralOnly = kinds_ == Kinds::Structural;
    // Backwards, because removal moves the last spring into the hole: that spring has
    // already been tested, and the ones still to test keep their indices.
    for (std::size_t s = springs.size(); s-- > 0;) {
        if (structuralOnly && springs.kind[s] != SpringKind::Structural) continue;
        const Index a = springs.i[s], b = springs.j[s];
        const Real limit = ratio * springs.restLength[s];
        if ((cloth.x[b] - cloth.x[a]).squaredNorm() > limit * limit) {
            torn_.emplace_back(std::min(a, b), std::max(a, b));
            cloth.removeSpring(s);
        }
    }
    if (torn_.empty()) return;

    std::sort(torn_.begin(), torn_.end());
    const auto isTorn = [this](Index a, Index b) {
        return std::binary_search(torn_.begin(), torn_.end(),
                                  std::make_pair(std::min(a, b), std::max(a, b)));
    };
    TriangleArrays& triangles = cloth.triangles;
    for (std::size_t t = triangles.size(); t-- > 0;) {
        const auto& tri = triangles.v[t];
        if (isTorn(tri[0], tri[1]) || isTorn(tri[1], tri[2]) || isTorn(tri[2], tri[0]))
            triangles.remove(t);
    }
}

}  // namespace weft::tearing
