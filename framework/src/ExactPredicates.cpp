// Exact orientation predicates: a double evaluation with an error bound, and an exact one in
// floating-point expansions when the bound cannot decide.
//
// Why the exact stage is exact on float inputs: a float has a 24-bit significand, so the
// product of two floats (48 bits) is a double without rounding, and the product of that
// double with a third float is two doubles exactly (twoProduct). Writing each determinant as
// a sum of such products of the input coordinates themselves, never of their rounded
// differences, leaves only exact sums to do. Magnitudes stay far from the double range's
// ends: a nonzero product of three floats lies between 2^-447 and 2^385.

#include <weft/ExactPredicates.h>

#include "ExactSum.h"

#include <cmath>

namespace weft {

namespace {

// The unit roundoff of double, 2^-53.
constexpr double kUnitRoundoff = 0x1p-53;

// The double evaluation of u . (v x w) from rounded differences makes at most eight roundings
// along any one of its six products (three differences, two products, the minor's
// difference, two sums), so its error stays below 8.0000001 u times the permanent (the same
// sum with every product's absolute value); computing the permanent and the bound rounds a
// little more. Twelve u leaves room for all of that.
constexpr double kOrient3dBound = 12 * kUnitRoundoff;
// Two differences, a product and a difference: four roundings.
constexpr double kOrient2dBound = 6 * kUnitRoundoff;

int signOf(double value) { return (value > 0) - (value < 0); }

// Adds sign * det[p; q; r] exactly: six products of three coordinates.
void addDeterminant(exact::Expansion<48>& sum, double sign, const Vec3& p, const Vec3& q,
                    const Vec3& r) {
    const double px = p.x(), py = p.y(), pz = p.z();
    const double qx = q.x(), qy = q.y(), qz = q.z();
    const double rx = r.x(), ry = r.y(), rz = r.z();
    // Each product of two floats is exact in double; negation is exact too.
    sum.addProduct(sign * (px * qy), rz);
    sum.addProduct(-sign * (px * qz), ry);
    sum.addProduct(-sign * (py * qx), rz);
    sum.addProduct(sign * (py * qz), rx);
    sum.addProduct(sign * (pz * qx), ry);
    sum.addProduct(-sign * (pz * qy), rx);
}

int orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    // det[b - a; c - a; d - a] expanded by multilinearity: the terms with a twice vanish.
    exact::Expansion<48> sum;
    addDeterminant(sum, 1, b, c, d);
    addDeterminant(sum, -1, a, c, d);
    addDeterminant(sum, 1, a, b, d);
    addDeterminant(sum, -1, a, b, c);
    return sum.sign();
}

int orient2dExact(const Vec2& a, const Vec2& b, const Vec2& c) {
    // (b - a) x (c - a) = ax by - ax cy - ay bx + ay cx + bx cy - by cx, six exact products.
    const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y(), cx = c.x(), cy = c.y();
    exact::Expansion<6> sum;
    sum.add(ax * by);
    sum.add(-(ax * cy));
    sum.add(-(ay * bx));
    sum.add(ay * cx);
    sum.add(bx * cy);
    sum.add(-(by * cx));
    return sum.sign();
}

}  // namespace

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const double ux = double(b.x()) - a.x(), uy = double(b.y()) - a.y(), uz = double(b.z()) - a.z();
    const double vx = double(c.x()) - a.x(), vy = double(c.y()) - a.y(), vz = double(c.z()) - a.z();
    const double wx = double(d.x()) - a.x(), wy = double(d.y()) - a.y(), wz = double(d.z()) - a.z();
    const double vywz = vy * wz, vzwy = vz * wy;
    const double vzwx = vz * wx, vxwz = vx * wz;
    const double vxwy = vx * wy, vywx = vy * wx;
    const double det = ux * (vywz - vzwy) + uy * (vzwx - vxwz) + uz * (vxwy - vywx);
    const double permanent = std::abs(ux) * (std::abs(vywz) + std::abs(vzwy)) +
                             std::abs(uy) * (std::abs(vzwx) + std::abs(vxwz)) +
                             std::abs(uz) * (std::abs(vxwy) + std::abs(vywx));
    // A rounded difference is 0 only when the coordinates are equal, and no product of
    // nonzero differences underflows: a permanent of 0 means every term is exactly 0 (a flat
    // cloth in a coordinate plane, the commonest degenerate case).
    if (permanent == 0) return 0;
    if (std::abs(det) > kOrient3dBound * permanent) return signOf(det);
    return orient3dExact(a, b, c, d);
}

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
    const double ux = double(b.x()) - a.x(), uy = double(b.y()) - a.y();
    const double vx = double(c.x()) - a.x(), vy = double(c.y()) - a.y();
    const double uxvy = ux * vy, uyvx = uy * vx;
    const double det = uxvy - uyvx;
    const double permanent = std::abs(uxvy) + std::abs(uyvx);
    if (permanent == 0) return 0;
    if (std::abs(det) > kOrient2dBound * permanent) return signOf(det);
    return orient2dExact(a, b, c);
}

}  // namespace weft
