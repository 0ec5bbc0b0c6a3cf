#include "WindArrows.h"

#include <weft/Cloth.h>

#include <algorithm>
#include <cmath>

namespace weft::aerodynamics {

namespace {

// Lattice points along the longest side of the box; fewer along the others, at least two.
constexpr int kAlongLongest = 6;

}  // namespace

void addWindArrows(const WindField& field, double time, const Cloth& cloth, OverlayShapes& shapes) {
    const double top = field.typicalMaxSpeed();
    if (field.still() || !(top > 0) || cloth.particleCount() == 0) return;
    Eigen::AlignedBox3d box;
    for (const Vec3& x : cloth.x) box.extend(x.cast<double>());
    // A margin around the cloth, so that the air it is about to meet shows too.
    const double size = std::max(box.diagonal().norm(), 0.1);
    box.extend(box.min() - Vec3d::Constant(0.2 * size));
    box.extend(box.max() + Vec3d::Constant(0.2 * size));
    const Vec3d extent = box.diagonal();
    const double spacing = extent.maxCoeff() / (kAlongLongest - 1);
    int count[3];
    for (int a = 0; a < 3; ++a)
        count[a] = std::clamp(int(std::lround(extent[a] / spacing)) + 1, 2, kAlongLongest);
    const double scale = 0.8 * spacing / top;
    const WindField::Instant air = field.at(time);
    const Vec3 slow(0.35f, 0.65f, 0.95f), fast(0.98f, 0.55f, 0.2f);
    for (int i = 0; i < count[0]; ++i)
        for (int j = 0; j < count[1]; ++j)
            for (int k = 0; k < count[2]; ++k) {
                const Vec3d at = box.min() + Vec3d(extent.x() * i / (count[0] - 1),
                                                   extent.y() * j / (count[1] - 1),
                                                   extent.z() * k / (count[2] - 1));
                const Vec3d u = air.velocity(at);
                const double speed = u.norm();
                if (!(speed > 0)) continue;
                const Vec3d half = 0.5 * scale * u;
                const Real mix = Real(std::clamp(speed / top, 0.0, 1.0));
                shapes.arrows.push_back({(at - half).cast<Real>(), (at + half).cast<Real>(),
                                         slow + mix * (fast - slow)});
            }
}

}  // namespace weft::aerodynamics
