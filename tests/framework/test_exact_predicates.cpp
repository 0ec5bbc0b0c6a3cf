// The exact orientation predicates against truths that do not come from them: signs of
// configurations chosen by hand, and random near-degenerate configurations whose determinant
// is computed exactly in 128-bit integers (integer coordinates below 2^24 are exact floats, and
// scaling by a power of two changes neither the floats' exactness nor the sign).

#include <weft/ExactPredicates.h>

#include <QtTest>
#include <array>
#include <cmath>
#include <random>

using namespace weft;

namespace {

using IPoint = std::array<long long, 3>;
__extension__ typedef __int128 Int128;  // a GCC and Clang extension, exact to 2^127

// ((b - a) x (c - a)) . (d - a) in exact integer arithmetic: differences below 2^24, products
// of three below 2^72.
int integerOrient3d(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
    Int128 u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k) {
        u[k] = b[k] - a[k];
        v[k] = c[k] - a[k];
        w[k] = d[k] - a[k];
    }
    const Int128 det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                       u[2] * (v[0] * w[1] - v[1] * w[0]);
    return (det > 0) - (det < 0);
}

Vec3 toFloat(const IPoint& p, float scale) {
    return Vec3(float(p[0]) * scale, float(p[1]) * scale, float(p[2]) * scale);
}

float up(float x) { return std::nextafter(x, INFINITY); }
float down(float x) { return std::nextafter(x, -INFINITY); }

}  // namespace

class TestExactPredicates : public QObject {
    Q_OBJECT
private slots:
    void orient3dSignConvention() {
        const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);  // counter-clockwise seen from +z
        QCOMPARE(orient3d(a, b, c, Vec3(0.3f, 0.3f, 1)), 1);
        QCOMPARE(orient3d(a, b, c, Vec3(0.3f, 0.3f, -1)), -1);
        QCOMPARE(orient3d(a, b, c, Vec3(7, -5, 0)), 0);
        QCOMPARE(orient3d(a, c, b, Vec3(0.3f, 0.3f, 1)), -1);
        // Collinear a, b, c: no plane, 0 for every d.
        QCOMPARE(orient3d(a, b, Vec3(2, 0, 0), Vec3(0, 0, 1)), 0);
    }

    void orient2dSignConvention() {
        QCOMPARE(orient2d(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)), 1);
        QCOMPARE(orient2d(Vec2(0, 0), Vec2(0, 1), Vec2(1, 0)), -1);
        QCOMPARE(orient2d(Vec2(0, 0), Vec2(1, 1), Vec2(3, 3)), 0);
        QCOMPARE(orient2d(Vec2(2, 2), Vec2(2, 2), Vec2(3, 1)), 0);
    }

    // Points of the plane x + y + z = 1 chosen so that the sum is exact: coplanar exactly,
    // and one float step away on either side.
    void oneStepOffATiltedPlane() {
        const Vec3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);  // normal (1, 1, 1) / sqrt 3
        const Vec3 on(0.25f, 0.25f, 0.5f);
        QCOMPARE(orient3d(a, b, c, on), 0);
        QCOMPARE(orient3d(a, b, c, Vec3(0.25f, 0.25f, up(0.5f))), 1);
        QCOMPARE(orient3d(a, b, c, Vec3(0.25f, 0.25f, down(0.5f))), -1);
        QCOMPARE(orient3d(a, b, c, Vec3(0.125f, 0.375f, 0.5f)), 0);
        QCOMPARE(orient3d(a, b, c, Vec3(down(0.125f), 0.375f, 0.5f)), -1);
        // Far from the triangle, where the determinant is a sum of large cancelling terms.
        QCOMPARE(orient3d(a, b, c, Vec3(4096.5f, -4096.25f, 0.75f)), 0);
        QCOMPARE(orient3d(a, b, c, Vec3(4096.5f, -4096.25f, up(0.75f))), 1);
    }

    void oneStepOffALineInThePlane() {
        const Vec2 a(0.5f, 0.5f), b(12, 12);
        QCOMPARE(orient2d(a, b, Vec2(24, 24)), 0);
        QCOMPARE(orient2d(a, b, Vec2(down(24), 24)), 1);
        QCOMPARE(orient2d(a, b, Vec2(up(24), 24)), -1);
        // Points near each other far from the origin.
        const Vec2 p(1e6f, 1e6f), q(up(1e6f), up(1e6f));
        QCOMPARE(orient2d(p, q, Vec2(up(up(1e6f)), up(up(1e6f)))), 0);
        QCOMPARE(orient2d(p, q, Vec2(up(up(1e6f)), up(up(up(1e6f))))), 1);
    }

    // The extremes of float: subnormal offsets, and coordinates near the largest float.
    void extremeMagnitudes() {
        const float tiny = std::nextafter(0.0f, 1.0f);  // the smallest subnormal
        const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
        QCOMPARE(orient3d(a, b, c, Vec3(0.5f, 0.5f, tiny)), 1);
        QCOMPARE(orient3d(a, b, c, Vec3(0.5f, 0.5f, -tiny)), -1);
        QCOMPARE(orient3d(Vec3(0, 0, 0), Vec3(tiny, 0, 0), Vec3(0, tiny, 0), Vec3(0, 0, tiny)), 1);
        const float big = 1e38f;
        QCOMPARE(orient3d(Vec3(-big, -big, 0), Vec3(big, -big, 0), Vec3(-big, big, 0),
                          Vec3(big, big, tiny)),
                 1);
        QCOMPARE(orient3d(Vec3(-big, -big, 0), Vec3(big, -big, 0), Vec3(-big, big, 0),
                          Vec3(big, big, 0)),
                 0);
        QCOMPARE(orient2d(Vec2(-big, -big), Vec2(big, big), Vec2(big, down(big))), -1);
        QCOMPARE(orient2d(Vec2(0, 0), Vec2(tiny, tiny), Vec2(big, big)), 0);
    }

    // Swapping two points flips the sign; an even permutation keeps it.
    void permutations() {
        std::mt19937 random(7);
        std::uniform_real_distribution<float> coordinate(-1, 1);
        for (int n = 0; n < 200; ++n) {
            Vec3 p[4];
            for (Vec3& q : p) q = Vec3(coordinate(random), coordinate(random), coordinate(random));
            // Nearly coplanar d: the exact stage decides.
            p[3] = p[0] + 0.5f * (p[1] - p[0]) + 0.25f * (p[2] - p[0]);
            const int s = orient3d(p[0], p[1], p[2], p[3]);
            QCOMPARE(orient3d(p[1], p[0], p[2], p[3]), -s);
            QCOMPARE(orient3d(p[0], p[1], p[3], p[2]), -s);
            QCOMPARE(orient3d(p[1], p[2], p[0], p[3]), s);
            QCOMPARE(orient3d(p[3], p[2], p[1], p[0]), s);
            QCOMPARE(orient3d(p[1], p[0], p[3], p[2]), s);
        }
    }

    // Random integer points, d exactly coplanar with a, b, c or one unit off it, at several
    // scales: every sign against the 128-bit integer determinant. The edges are up to 2^21
    // long, so that the products in the determinant need more bits than a double has.
    void nearlyCoplanarAgainstIntegers() {
        std::mt19937_64 random(2024);
        std::uniform_int_distribution<long long> coordinate(-(1 << 21), 1 << 21);
        std::uniform_int_distribution<long long> small(-1, 1);
        const float scales[] = {1.0f, 0x1p-30f, 0x1p-100f, 0x1p+90f};
        int zeros = 0, nonzeros = 0;
        for (int n = 0; n < 4000; ++n) {
            IPoint a, b, c, d;
            for (int k = 0; k < 3; ++k) {
                a[k] = coordinate(random);
                b[k] = a[k] + coordinate(random);
                c[k] = a[k] + coordinate(random);
            }
            // |d| < 2^23: every coordinate is an exact float.
            const long long s = small(random), t = small(random);
            for (int k = 0; k < 3; ++k) d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
            if (n % 2) d[n % 3] += small(random);  // off the plane by a unit, or on it
            const int truth = integerOrient3d(a, b, c, d);
            (truth == 0 ? zeros : nonzeros)++;
            for (float scale : scales) {
                const Vec3 fa = toFloat(a, scale), fb = toFloat(b, scale), fc = toFloat(c, scale),
                           fd = toFloat(d, scale);
                QCOMPARE(orient3d(fa, fb, fc, fd), truth);
                // The same plane seen along z: the 2D predicate on the x, y coordinates.
                const int truth2d = integerOrient3d({a[0], a[1], 0}, {b[0], b[1], 0},
                                                    {c[0], c[1], 0}, {a[0], a[1], 1});
                QCOMPARE(orient2d(fa.head<2>(), fb.head<2>(), fc.head<2>()), truth2d);
            }
        }
        // Both kinds of case were drawn.
        QVERIFY(zeros > 500 && nonzeros > 500);
    }
};

QTEST_GUILESS_MAIN(TestExactPredicates)
#include "test_exact_predicates.moc"
