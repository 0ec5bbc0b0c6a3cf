#pragma once
// cos(x) in double, inline: the turbulence takes one cosine per mode per triangle per
// substep, tens of millions a simulated second, and the library's cos, a call with a range
// reduction good for any argument, costs about three times as much. The argument is reduced
// to r in [-pi/4, pi/4] by the nearest multiple n of pi/2, subtracted in three parts
// (Cody and Waite 1980) so that n pi/2 is exact for |n| < 2^20; then cos r or sin r by the
// kernel polynomials of fdlibm (Sun Microsystems, 1993), as n mod 4 requires. Within
// kReducedRange the result is within an ulp or two of the true cosine; beyond it (phases
// of a million radians, which a scene reaches only with eddies a thousand times smaller than
// its distance from the origin) it falls back on std::cos. Plain arithmetic, so the same
// bits on every thread.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace weft::aerodynamics {

inline constexpr double kReducedRange = 1.0e6;

inline double cosine(double x) {
    if (!(std::abs(x) < kReducedRange)) return std::cos(x);
    constexpr double twoOverPi = 6.36619772367581382433e-01;
    // Adding 1.5 * 2^52 rounds to an integer held in the low bits of the mantissa.
    constexpr double shifter = 6755399441055744.0;
    double rounded = x * twoOverPi + shifter;
    std::uint64_t bits;
    std::memcpy(&bits, &rounded, sizeof bits);
    const unsigned quadrant = unsigned(bits & 3u);
    rounded -= shifter;
    // pi/2 = p1 + p2 + p3, p1 and p2 with 33 significant bits: n p1 and n p2 are exact.
    constexpr double p1 = 1.57079632673412561417e+00, p2 = 6.07710050650619224932e-11,
                     p3 = 2.02226624879595063154e-21;
    const double r = ((x - rounded * p1) - rounded * p2) - rounded * p3;
    const double z = r * r;
    constexpr double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03,
                     c3 = 2.48015872894767294178e-05, c4 = -2.75573143513906633035e-07,
                     c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
    constexpr double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03,
                     s3 = -1.98412698298579493134e-04, s4 = 2.75573137070700676789e-06,
                     s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
    const double cosR = 1.0 - 0.5 * z + z * z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * (c5 + z * c6)))));
    const double sinR = r + r * z * (s1 + z * (s2 + z * (s3 + z * (s4 + z * (s5 + z * s6)))));
    // cos(r + n pi/2) = cos r, -sin r, -cos r, sin r for n = 0, 1, 2, 3 (mod 4).
    const double magnitude = (quadrant & 1u) ? sinR : cosR;
    return ((quadrant + 1u) & 2u) ? -magnitude : magnitude;
}

}  // namespace weft::aerodynamics
