#pragma once
// Cosines of many phases at once, in double, for the turbulence: one per mode per triangle per
// substep, tens of millions a simulated second, where the library's cos, a call with a range
// reduction good for any argument, costs several times as much and runs one at a time.
//
// Each phase x is reduced to r in [-pi/2, pi/2] by the nearest multiple n of pi, subtracted
// in three parts (Cody and Waite 1980) so that n pi is exact for |n| < 2^20; then
// cos x = (-1)^n cos r, with cos r from its Taylor series to r^22 (the first term left out is
// below 1e-19 on that interval). n, its parity and the sign are worked out in double
// arithmetic alone (the rounding trick of adding and subtracting 1.5 * 2^52), so the loop has
// no branch and no integer conversion and the compiler runs it two phases at a time. Within
// kReducedRange the result is within a few ulps of the true cosine; phases beyond it (a
// million radians: eddies a thousand times smaller than the scene's distance from the
// origin) send the whole array to std::cos. Plain IEEE arithmetic in a fixed order: the same
// bits on every thread.

#include <cmath>

namespace weft::aerodynamics {

inline constexpr double kReducedRange = 1.0e6;

// out[i] = cos(x[i]) for i < count.
inline void cosines(const double* x, double* out, int count) {
    bool inRange = true;
    for (int i = 0; i < count; ++i) inRange &= std::abs(x[i]) < kReducedRange;
    if (!inRange) {
        for (int i = 0; i < count; ++i) out[i] = std::cos(x[i]);
        return;
    }
    constexpr double invPi = 3.18309886183790671538e-01;
    // Added and subtracted, 1.5 * 2^52 rounds a double of magnitude below 2^51 to an integer.
    constexpr double shifter = 6755399441055744.0;
    // pi = p1 + p2 + p3, p1 and p2 with 33 significant bits: n p1 and n p2 are exact.
    constexpr double p1 = 3.14159265346825122833e+00, p2 = 1.21542010130123844986e-10,
                     p3 = 4.04453249759190126308e-21;
    // (-1)^k / (2k)! for k = 11 down to 1, for Horner's rule in z = r^2.
    constexpr double series[] = {-1.0 / 1.1240007277776077e21,
                                 1.0 / 2432902008176640000.0,
                                 -1.0 / 6402373705728000.0,
                                 1.0 / 20922789888000.0,
                                 -1.0 / 87178291200.0,
                                 1.0 / 479001600,
                                 -1.0 / 3628800,
                                 1.0 / 40320,
                                 -1.0 / 720,
                                 1.0 / 24,
                                 -1.0 / 2};
    for (int i = 0; i < count; ++i) {
        const double n = (x[i] * invPi + shifter) - shifter;
        const double r = ((x[i] - n * p1) - n * p2) - n * p3;
        const double z = r * r;
        double sum = series[0];
        for (int k = 1; k < 11; ++k) sum = sum * z + series[k];
        const double cosR = 1 + z * sum;
        // floor(n / 2): n / 2 - 1/4 rounded to the nearest integer, never a tie.
        const double half = (n * 0.5 - 0.25 + shifter) - shifter;
        const double odd = n - 2 * half;  // 0 or 1
        out[i] = (1 - 2 * odd) * cosR;
    }
}

}  // namespace weft::aerodynamics
