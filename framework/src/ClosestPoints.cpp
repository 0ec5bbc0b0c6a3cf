#include <weft/ClosestPoints.h>

#include <algorithm>
#include <cmath>

namespace weft {

// Ericson, Real-Time Collision Detection (2005), 5.1.5: the Voronoi regions of the vertices,
// then of the edges, then the face.
PointTriangleClosest closestOnTriangle(const Vec3d& p, const Vec3d& a, const Vec3d& b,
                                       const Vec3d& c) {
    PointTriangleClosest out;
    const auto finish = [&](double wa, double wb, double wc) {
        out.weight[0] = wa;
        out.weight[1] = wb;
        out.weight[2] = wc;
        out.distance = (p - (wa * a + wb * b + wc * c)).norm();
        return out;
    };
    const Vec3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return finish(1, 0, 0);
    const Vec3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return finish(0, 1, 0);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return finish(1 - v, v, 0);
    }
    const Vec3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return finish(0, 0, 1);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return finish(1 - w, 0, w);
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return finish(0, 1 - w, w);
    }
    const double sum = va + vb + vc;
    // A degenerate triangle (all three zero) has no face region; its vertex a is as near as
    // the regions above left it.
    if (!(sum > 0)) return finish(1, 0, 0);
    const double v = vb / sum, w = vc / sum;
    return finish(1 - v - w, v, w);
}

// Ericson 5.1.9, with the degenerate segments (points) handled first.
SegmentsClosest closestBetweenSegments(const Vec3d& p0, const Vec3d& p1, const Vec3d& q0,
                                       const Vec3d& q1) {
    constexpr double kTiny = 1e-30;
    const Vec3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    if (a <= kTiny && e <= kTiny) {
        s = t = 0;
    } else if (a <= kTiny) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= kTiny) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2);
            const double denominator = a * e - b * b;
            // Parallel segments: any s will do; 0, and t follows.
            s = denominator > 0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    SegmentsClosest out;
    out.s = s;
    out.t = t;
    out.distance = ((p0 + s * d1) - (q0 + t * d2)).norm();
    return out;
}

}  // namespace weft
