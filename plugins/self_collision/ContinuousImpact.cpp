#include "ContinuousImpact.h"

#include <weft/ClosestPoints.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::self_collision {

namespace {

// Coefficients smaller than this times the size of their terms are rounding, not geometry.
constexpr double kRounding = 1e-12;
// Conservative advancement gives up, reporting a hit, after this many steps (a pair grazing
// just outside the gap for the whole substep).
constexpr int kMaxAdvances = 64;

struct Cubic {
    double c[4] = {0, 0, 0, 0};  // c[0] + c[1] t + c[2] t^2 + c[3] t^3
    double operator()(double t) const { return ((c[3] * t + c[2]) * t + c[1]) * t + c[0]; }
    double slope(double t) const { return (3 * c[3] * t + 2 * c[2]) * t + c[1]; }
};

// The root of f in [lo, hi], where f is monotone and changes sign (f(lo) = flo): Newton's
// steps kept inside the bracket, a bisection wherever a step would leave it or shrink it less
// than bisection would. Bisection alone takes some 50 halvings to the last bit; this takes a
// handful, and the root test runs for every pair that crosses its plane in a substep.
double rootInBracket(const Cubic& f, double lo, double flo, double hi) {
    double t = 0.5 * (lo + hi);
    double lastStep = hi - lo;
    for (int it = 0; it < 64 && hi - lo > 1e-15; ++it) {
        const double ft = f(t);
        if (ft == 0) return t;
        if ((ft < 0) == (flo < 0)) {
            lo = t;
            flo = ft;
        } else {
            hi = t;
        }
        const double slope = f.slope(t);
        const double newton = slope != 0 ? t - ft / slope : lo - 1;
        if (newton > lo && newton < hi && std::abs(newton - t) < 0.5 * lastStep) {
            lastStep = std::abs(newton - t);
            t = newton;
            if (lastStep <= 1e-16) return t;
        } else {
            lastStep = hi - lo;
            t = 0.5 * (lo + hi);
        }
    }
    return t;
}

// (B x C) . P for B, C and P moving linearly from B0, C0, P0 by dB, dC, dP.
Cubic tripleProduct(const Vec3d& B0, const Vec3d& dB, const Vec3d& C0, const Vec3d& dC,
                    const Vec3d& P0, const Vec3d& dP) {
    const Vec3d n0 = B0.cross(C0);
    const Vec3d n1 = B0.cross(dC) + dB.cross(C0);
    const Vec3d n2 = dB.cross(dC);
    Cubic f;
    f.c[0] = n0.dot(P0);
    f.c[1] = n0.dot(dP) + n1.dot(P0);
    f.c[2] = n1.dot(dP) + n2.dot(P0);
    f.c[3] = n2.dot(dP);
    return f;
}

// The times worth measuring, ascending: the roots of f in [0, 1] (0 itself only when the
// pair starts coplanar), the extrema inside (0, 1), where f may touch 0 without changing
// sign, and 1. At most 7.
int candidateTimes(const Cubic& f, bool startsCoplanar, double* times) {
    double ends[4] = {0, 0, 0, 0};
    int count = 0;
    ends[count++] = 0;
    // f' = c1 + 2 c2 t + 3 c3 t^2, solved the stable way.
    const double a = 3 * f.c[3], b = 2 * f.c[2], c = f.c[1];
    double extrema[2];
    int extremumCount = 0;
    if (a == 0) {
        if (b != 0) extrema[extremumCount++] = -c / b;
    } else {
        const double discriminant = b * b - 4 * a * c;
        if (discriminant >= 0) {
            const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
            extrema[extremumCount++] = q / a;
            if (q != 0) extrema[extremumCount++] = c / q;
        }
    }
    std::sort(extrema, extrema + extremumCount);
    for (int e = 0; e < extremumCount; ++e)
        if (extrema[e] > 0 && extrema[e] < 1) ends[count++] = extrema[e];
    ends[count++] = 1;

    int found = 0;
    if (startsCoplanar) times[found++] = 0;
    for (int i = 0; i + 1 < count; ++i) {
        const double lo = ends[i], hi = ends[i + 1];
        const double flo = f(lo), fhi = f(hi);
        // Monotone between two extrema.
        if ((flo < 0) != (fhi < 0) && flo != 0 && fhi != 0)
            times[found++] = rootInBracket(f, lo, flo, hi);
        times[found++] = ends[i + 1];  // an extremum, or 1
    }
    std::sort(times, times + found);
    return found;
}

// A vertex-face or an edge-edge pair, seen through what the test needs of it.
struct VertexFace {
    static Cubic coplanarity(const PairMotion& m) {
        const Vec3d* s = m.start;
        const Vec3d* e = m.end;
        const Vec3d B0 = s[2] - s[1], C0 = s[3] - s[1], P0 = s[0] - s[1];
        return tripleProduct(B0, (e[2] - e[1]) - B0, C0, (e[3] - e[1]) - C0, P0,
                             (e[0] - e[1]) - P0);
    }
    static double closest(const Vec3d* x, double* weight) {
        const PointTriangleClosest c = closestOnTriangle(x[0], x[1], x[2], x[3]);
        weight[0] = 1;
        for (int k = 0; k < 3; ++k) weight[k + 1] = -c.weight[k];
        return c.distance;
    }
    static Vec3d planeNormal(const Vec3d* x) { return (x[2] - x[1]).cross(x[3] - x[1]); }
    static double planeScale(const Vec3d* x) { return (x[2] - x[1]).norm() * (x[3] - x[1]).norm(); }
    static bool isFirst(int k) { return k == 0; }
};

struct EdgeEdge {
    static Cubic coplanarity(const PairMotion& m) {
        const Vec3d* s = m.start;
        const Vec3d* e = m.end;
        const Vec3d U0 = s[1] - s[0], V0 = s[3] - s[2], W0 = s[2] - s[0];
        return tripleProduct(U0, (e[1] - e[0]) - U0, V0, (e[3] - e[2]) - V0, W0,
                             (e[2] - e[0]) - W0);
    }
    static double closest(const Vec3d* x, double* weight) {
        const SegmentsClosest c = closestBetweenSegments(x[0], x[1], x[2], x[3]);
        weight[0] = 1 - c.s;
        weight[1] = c.s;
        weight[2] = -(1 - c.t);
        weight[3] = -c.t;
        return c.distance;
    }
    static Vec3d planeNormal(const Vec3d* x) { return (x[1] - x[0]).cross(x[3] - x[2]); }
    static double planeScale(const Vec3d* x) { return (x[1] - x[0]).norm() * (x[3] - x[2]).norm(); }
    static bool isFirst(int k) { return k < 2; }
};

Vec3d combine(const double* weight, const Vec3d* x) {
    Vec3d r = Vec3d::Zero();
    for (int k = 0; k < 4; ++k) r += weight[k] * x[k];
    return r;
}

// Whether the pair is within the gap at time t, and if so the impact there.
template <class Pair>
bool touchesAt(const PairMotion& m, double t, double gap, Impact& impact,
               const Cubic* coplanarity = nullptr) {
    Vec3d x[4];
    for (int k = 0; k < 4; ++k) x[k] = m.start[k] + t * (m.end[k] - m.start[k]);
    // f(t) / |plane normal| is the distance between the planes (or lines) of the two
    // primitives, which the distance between them cannot be below: most candidate times
    // are cleared by it without the nearest points.
    if (coplanarity && std::abs((*coplanarity)(t)) >= gap * Pair::planeNormal(x).norm())
        return false;
    double weight[4];
    const double distance = Pair::closest(x, weight);
    if (!(distance < gap)) return false;
    const Vec3d r0 = combine(weight, m.start), r1 = combine(weight, m.end);
    const Vec3d r = combine(weight, x);
    // The plane's normal when it has one; else the direction between the nearest points,
    // now or at the start.
    Vec3d n = Pair::planeNormal(x);
    if (n.norm() > kRounding * Pair::planeScale(x)) {
        n.normalize();
        const double side = n.dot(r0);
        // Oriented towards where the first primitive came from; a pair that started in the
        // plane is put back against its motion.
        if (side < 0 || (side == 0 && n.dot(r1 - r0) > 0)) n = -n;
    } else if (r.norm() > 0) {
        n = r.normalized();
    } else if (r0.norm() > 0) {
        n = r0.normalized();
    } else {
        n = Vec3d::UnitY();
    }
    // Already in contact at the start: a collision only if the pair does not end clear of
    // the side it started on.
    if (t == 0 && !(n.dot(r1) < gap)) return false;
    impact.time = t;
    for (int k = 0; k < 4; ++k) impact.weight[k] = weight[k];
    impact.normal = n;
    return true;
}

template <class Pair>
bool advanceConservatively(const PairMotion& m, double gap, Impact& impact) {
    double speed = 0;  // bounds |d distance / dt| over the substep
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (Pair::isFirst(i) && !Pair::isFirst(j))
                speed = std::max(speed, ((m.end[i] - m.start[i]) - (m.end[j] - m.start[j])).norm());
    double t = 0;
    for (int step = 0; step < kMaxAdvances; ++step) {
        Vec3d x[4];
        for (int k = 0; k < 4; ++k) x[k] = m.start[k] + t * (m.end[k] - m.start[k]);
        double weight[4];
        const double distance = Pair::closest(x, weight);
        if (distance < gap) return touchesAt<Pair>(m, t, gap, impact);
        if (!(speed > 0)) return false;
        t += (distance - 0.5 * gap) / speed;
        if (t >= 1) return false;
    }
    // Gave up: a hit, conservatively, with the impact measured as if the gap were infinite.
    return touchesAt<Pair>(m, t, std::numeric_limits<double>::infinity(), impact);
}

template <class Pair>
bool firstImpact(const PairMotion& m, double gap, Impact& impact) {
    const Cubic f = Pair::coplanarity(m);
    // The coefficients are sums of products of three of the points' separations and
    // motions: rounding leaves about kRounding times the product of their sizes.
    double scale = 1;
    for (int k = 1; k < 4; ++k)
        scale *= (m.start[k] - m.start[0]).norm() + (m.end[k] - m.end[0]).norm();
    const double noise = kRounding * scale;
    const double largest =
        std::max({std::abs(f.c[0]), std::abs(f.c[1]), std::abs(f.c[2]), std::abs(f.c[3])});
    if (largest <= noise) return advanceConservatively<Pair>(m, gap, impact);
    double times[8];
    const int count = candidateTimes(f, std::abs(f.c[0]) <= noise, times);
    for (int i = 0; i < count; ++i)
        if (touchesAt<Pair>(m, times[i], gap, impact, &f)) return true;
    return false;
}

}  // namespace

bool vertexFaceImpact(const PairMotion& motion, double gap, Impact& impact) {
    return firstImpact<VertexFace>(motion, gap, impact);
}

bool edgeEdgeImpact(const PairMotion& motion, double gap, Impact& impact) {
    return firstImpact<EdgeEdge>(motion, gap, impact);
}

}  // namespace weft::self_collision
