#include "LensBlock.h"

#include "VectorClones.h"

#include <cmath>

namespace weft::xpbd {

namespace {

constexpr std::size_t N = LensBlock::kSize;

// Eigen's order for the sum of three terms (a dot product or a squared norm of a Vec3).
inline Real sum3(Real a, Real b, Real c) { return a + (b + c); }

}  // namespace

WEFT_VECTOR_CLONES std::size_t LensBlock::findOutside(const Vec3& a, const Vec3& b) {
    const Real ax = a.x(), ay = a.y(), az = a.z(), bx = b.x(), by = b.y(), bz = b.z();
    unsigned count = 0;
    for (std::size_t i = 0; i < N; ++i) {
        const Real dax = x[i] - ax, day = y[i] - ay, daz = z[i] - az;
        const Real dbx = x[i] - bx, dby = y[i] - by, dbz = z[i] - bz;
        const Real toA = sum3(dax * dax, day * day, daz * daz);
        const Real toB = sum3(dbx * dbx, dby * dby, dbz * dbz);
        const Real da2 = swapped[i] ? toB : toA, db2 = swapped[i] ? toA : toB;
        // Negated as the scalar code tests "inside both", so that a NaN counts as outside.
        const bool out = !((da2 <= ra[i] * ra[i]) & (db2 <= rb[i] * rb[i]));
        outside[i] = out;
        count += out;
    }
    return count;
}

WEFT_VECTOR_CLONES void LensBlock::project(const Vec3& a, const Vec3& b,
                                           const Tethers::Axis& axis) {
    const Real x0 = a.x(), y0 = a.y(), z0 = a.z(), x1 = b.x(), y1 = b.y(), z1 = b.z();
    const Real u0 = axis.u.x(), v0 = axis.u.y(), w0 = axis.u.z();
    const Real span = axis.span, span2 = axis.span2, halfInverse = axis.halfInverse;
    for (std::size_t i = 0; i < N; ++i) {
        // The lane's own anchors and axis, first anchor first.
        const bool s = swapped[i];
        const Real ax = s ? x1 : x0, ay = s ? y1 : y0, az = s ? z1 : z0;
        const Real bx = s ? x0 : x1, by = s ? y0 : y1, bz = s ? z0 : z1;
        const Real ux = s ? -u0 : u0, uy = s ? -v0 : v0, uz = s ? -w0 : w0;
        const Real px = x[i], py = y[i], pz = z[i], ra_ = ra[i], rb_ = rb[i];
        const Real dax = px - ax, day = py - ay, daz = pz - az;
        const Real dbx = px - bx, dby = py - by, dbz = pz - bz;
        const Real da2 = sum3(dax * dax, day * day, daz * daz);
        const Real db2 = sum3(dbx * dbx, dby * dby, dbz * dbz);
        const bool outA = da2 > ra_ * ra_, outB = db2 > rb_ * rb_;
        // The circle's axial coordinate and squared radius.
        const Real t = (span2 + ra_ * ra_ - rb_ * rb_) * halfInverse;
        const Real rho2 = ra_ * ra_ - t * t;
        needsScalar[i] = (span > ra_ + rb_) | !(rho2 > Real(0));
        const Real tp = sum3(dax * ux, day * uy, daz * uz);
        const bool onA = outA & timesRootAtMost(t, da2, ra_ * tp);
        const bool onB = outB & timesRootAtMost(span - t, db2, rb_ * (span - tp));
        // On sphere A, on sphere B.
        const Real sa = ra_ / std::sqrt(da2), sb = rb_ / std::sqrt(db2);
        const Real qax = ax + dax * sa, qay = ay + day * sa, qaz = az + daz * sa;
        const Real qbx = bx + dbx * sb, qby = by + dby * sb, qbz = bz + dbz * sb;
        // On the circle: p's offset from its centre, without its part along the axis.
        const Real cx = ax + t * ux, cy = ay + t * uy, cz = az + t * uz;
        Real rx = px - cx, ry = py - cy, rz = pz - cz;
        const Real along = sum3(rx * ux, ry * uy, rz * uz);
        rx -= along * ux;
        ry -= along * uy;
        rz -= along * uz;
        const Real l2 = sum3(rx * rx, ry * ry, rz * rz);
        const bool onAxis = !(l2 > Real(0));
        const Real sc = std::sqrt(rho2 / l2);
        const Real qcx = onAxis ? cx : cx + rx * sc;
        const Real qcy = onAxis ? cy : cy + ry * sc;
        const Real qcz = onAxis ? cz : cz + rz * sc;
        // Selected last to first, each a select of two values (no branch): stays put within
        // both tethers, else sphere A's point, else sphere B's, else the circle's.
        const bool stays = !(outA | outB);
        Real nx = onB ? qbx : qcx, ny = onB ? qby : qcy, nz = onB ? qbz : qcz;
        nx = onA ? qax : nx;
        ny = onA ? qay : ny;
        nz = onA ? qaz : nz;
        x[i] = stays ? px : nx;
        y[i] = stays ? py : ny;
        z[i] = stays ? pz : nz;
    }
}

}  // namespace weft::xpbd
