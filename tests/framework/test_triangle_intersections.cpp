// trianglesIntersect against geometry built by hand, each case checked for both orders of the
// triangles and every order of their vertices (72 calls), and against an independent test on
// random triangles with small integer coordinates: the separating axis theorem, evaluated in
// exact integer arithmetic.
//
// Most hand-made cases use the triangle T = (0,0,0), (4,0,0), (0,4,0) in the plane z = 0:
// the points with x, y >= 0 and x + y <= 4. A "step" is one float step (std::nextafter).

#include <weft/TriangleIntersections.h>

#include <QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

using namespace weft;

namespace {

using Triangle = std::array<Vec3, 3>;

const Triangle kT{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0)};

float up(float x) { return std::nextafter(x, INFINITY); }
float down(float x) { return std::nextafter(x, -INFINITY); }
const float kTiny = std::nextafter(0.0f, 1.0f);  // one step above 0

bool intersect(const Triangle& a, const Triangle& b) {
    return trianglesIntersect(a[0], a[1], a[2], b[0], b[1], b[2]);
}

// Whether every order of the triangles and of their vertices gives `expected`; names the first
// that does not.
QString disagreement(const Triangle& a, const Triangle& b, bool expected) {
    std::array<int, 3> pa{0, 1, 2};
    do {
        std::array<int, 3> pb{0, 1, 2};
        do {
            const Triangle ra{a[pa[0]], a[pa[1]], a[pa[2]]}, rb{b[pb[0]], b[pb[1]], b[pb[2]]};
            if (intersect(ra, rb) != expected)
                return QString("A as %1%2%3, B as %4%5%6")
                    .arg(pa[0])
                    .arg(pa[1])
                    .arg(pa[2])
                    .arg(pb[0])
                    .arg(pb[1])
                    .arg(pb[2]);
            if (intersect(rb, ra) != expected) return "swapped";
        } while (std::next_permutation(pb.begin(), pb.end()));
    } while (std::next_permutation(pa.begin(), pa.end()));
    return {};
}

#define CHECK_PAIR(a, b, expected)                                           \
    do {                                                                     \
        const QString failure = disagreement(a, b, expected);                \
        QVERIFY2(failure.isEmpty(), qPrintable(#a " / " #b ": " + failure)); \
    } while (false)

using IPoint = std::array<long long, 3>;
using ITriangle = std::array<IPoint, 3>;

IPoint minus(const IPoint& p, const IPoint& q) { return {p[0] - q[0], p[1] - q[1], p[2] - q[2]}; }
IPoint cross(const IPoint& p, const IPoint& q) {
    return {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
}
long long dot(const IPoint& p, const IPoint& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; }
bool isZero(const IPoint& p) { return p[0] == 0 && p[1] == 0 && p[2] == 0; }
IPoint normal(const ITriangle& t) { return cross(minus(t[1], t[0]), minus(t[2], t[0])); }

// Two closed triangles of nonzero area are disjoint exactly when their projections on some
// axis are strictly apart, and the axes to try are the normals, the cross products of an edge
// of each, and (for coplanar triangles) each edge's normal within its plane.
bool separatingAxisIntersect(const ITriangle& a, const ITriangle& b) {
    const IPoint na = normal(a), nb = normal(b);
    std::vector<IPoint> axes{na, nb};
    for (int i = 0; i < 3; ++i) {
        const IPoint ea = minus(a[(i + 1) % 3], a[i]), eb = minus(b[(i + 1) % 3], b[i]);
        axes.push_back(cross(na, ea));
        axes.push_back(cross(nb, eb));
        for (int j = 0; j < 3; ++j) axes.push_back(cross(ea, minus(b[(j + 1) % 3], b[j])));
    }
    for (const IPoint& axis : axes) {
        if (isZero(axis)) continue;
        long long aMin = dot(axis, a[0]), aMax = aMin, bMin = dot(axis, b[0]), bMax = bMin;
        for (int k = 1; k < 3; ++k) {
            aMin = std::min(aMin, dot(axis, a[k]));
            aMax = std::max(aMax, dot(axis, a[k]));
            bMin = std::min(bMin, dot(axis, b[k]));
            bMax = std::max(bMax, dot(axis, b[k]));
        }
        if (aMax < bMin || bMax < aMin) return false;
    }
    return true;
}

Triangle toFloat(const ITriangle& t, float scale, const Vec3& offset) {
    Triangle f;
    for (int k = 0; k < 3; ++k)
        f[k] = Vec3(float(t[k][0]), float(t[k][1]), float(t[k][2])) * scale + offset;
    return f;
}

}  // namespace

class TestTriangleIntersections : public QObject {
    Q_OBJECT
private slots:
    void crossing() {
        // An edge of B pierces T's interior at (1, 1, 0).
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, -1), Vec3(1, 1, 1), Vec3(3, 3, 0)}), true);
        // B, in the plane x = 1, crosses T's plane along y >= 4, while T crosses B's plane
        // along y <= 3: apart. Lowered to y >= 3, B touches T's hypotenuse at (1, 3, 0); one
        // step higher, it misses again.
        CHECK_PAIR(kT, (Triangle{Vec3(1, 4, -1), Vec3(1, 4, 1), Vec3(1, 6, 0)}), false);
        CHECK_PAIR(kT, (Triangle{Vec3(1, 3, -1), Vec3(1, 3, 1), Vec3(1, 6, 0)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(1, up(3), -1), Vec3(1, up(3), 1), Vec3(1, 6, 0)}), false);
        // B's plane y = 5 misses T altogether.
        CHECK_PAIR(kT, (Triangle{Vec3(5, 5, -1), Vec3(5, 5, 1), Vec3(6, 5, 0)}), false);
        // Two triangles through each other, neither with a vertex inside the other.
        CHECK_PAIR(kT, (Triangle{Vec3(1, -1, -1), Vec3(1, -1, 1), Vec3(1, 5, 0)}), true);
    }

    void touchingAtAVertex() {
        // B's corner at T's corner, B above T elsewhere: the origin is common; one step up
        // there is no common point.
        CHECK_PAIR(kT, (Triangle{Vec3(0, 0, 0), Vec3(-1, 0, 1), Vec3(0, -1, 1)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(0, 0, kTiny), Vec3(-1, 0, 1), Vec3(0, -1, 1)}), false);
        // B's corner on T's face; one step above it, B misses; one step below, B pierces T.
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, 0), Vec3(0, 2, 3), Vec3(2, 2, 3)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, kTiny), Vec3(0, 2, 3), Vec3(2, 2, 3)}), false);
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, -kTiny), Vec3(0, 2, 3), Vec3(2, 2, 3)}), true);
        // B's corner on the middle of T's edge.
        CHECK_PAIR(kT, (Triangle{Vec3(2, 0, 0), Vec3(2, -1, 3), Vec3(3, -1, 3)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(2, -kTiny, 0), Vec3(2, -1, 3), Vec3(3, -1, 3)}), false);
    }

    void touchingAlongAnEdge() {
        // B stands in the plane y = 0 on part of T's edge along x.
        CHECK_PAIR(kT, (Triangle{Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(2, 0, -2)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(1, -kTiny, 0), Vec3(3, -kTiny, 0), Vec3(2, -kTiny, -2)}),
                   false);
        // B's edge crosses T's edge at (2, 0, 0); B meets the plane z = 0 along a segment from
        // there away from T. Tilting that edge by one step makes it cross just beside T or
        // just inside it.
        CHECK_PAIR(kT, (Triangle{Vec3(2, -1, -1), Vec3(2, 1, 1), Vec3(2, -3, 3)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(2, -1, -1), Vec3(2, down(1), 1), Vec3(2, -3, 3)}), false);
        CHECK_PAIR(kT, (Triangle{Vec3(2, -1, -1), Vec3(2, up(1), 1), Vec3(2, -3, 3)}), true);
    }

    void coplanar() {
        // Overlapping, one inside the other, disjoint.
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, 0), Vec3(5, 1, 0), Vec3(1, 5, 0)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(1, 2, 0)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(3, 3, 0), Vec3(5, 3, 0), Vec3(3, 5, 0)}), false);
        // Edges crossing with no vertex of either inside the other (a six-pointed star).
        CHECK_PAIR(kT, (Triangle{Vec3(-1, 3, 0), Vec3(3, -1, 0), Vec3(3, 3, 0)}), true);
        // Touching at a corner, along the hypotenuse, at a corner resting on the hypotenuse;
        // then that corner one step outside.
        CHECK_PAIR(kT, (Triangle{Vec3(4, 0, 0), Vec3(5, 0, 0), Vec3(5, 1, 0)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(4, 0, 0), Vec3(0, 4, 0), Vec3(4, 4, 0)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(2, 2, 0), Vec3(4, 4, 0), Vec3(2, 4, 0)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(up(2), 2, 0), Vec3(4, 4, 0), Vec3(2, 4, 0)}), false);
        // On a tilted plane, x + y + z = 1, where sums of these values are exact: touching at
        // the middle of an edge.
        const Triangle tilted{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
        CHECK_PAIR(tilted, (Triangle{Vec3(0.5f, 0.5f, 0), Vec3(1, 1, -1), Vec3(0.5f, 1, -0.5f)}),
                   true);
        // Moved within the plane to z = -2^-24, one step of 0.5 beyond T's edge z = 0.
        const float step = up(0.5f) - 0.5f;
        CHECK_PAIR(tilted,
                   (Triangle{Vec3(0.5f, up(0.5f), -step), Vec3(1, 1, -1), Vec3(0.5f, 1, -0.5f)}),
                   false);
    }

    void parallelPlanes() {
        const auto lifted = [](float z) {
            return Triangle{Vec3(0, 0, z), Vec3(4, 0, z), Vec3(0, 4, z)};
        };
        CHECK_PAIR(kT, lifted(1), false);
        CHECK_PAIR(kT, lifted(kTiny), false);
        CHECK_PAIR(kT, lifted(-kTiny), false);
        CHECK_PAIR(lifted(1), lifted(up(1)), false);
        CHECK_PAIR(lifted(1), lifted(1), true);
    }

    // A point that one step moves across a tilted triangle's plane, at the triangle's inside.
    void nearlyTouchingATiltedTriangle() {
        const Triangle tilted{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
        const auto poking = [](float z) {
            return Triangle{Vec3(0.25f, 0.25f, z), Vec3(1, 1, 1), Vec3(1, 0.5f, 1)};
        };
        CHECK_PAIR(tilted, poking(0.5f), true);
        CHECK_PAIR(tilted, poking(up(0.5f)), false);
        CHECK_PAIR(tilted, poking(down(0.5f)), true);
    }

    // Triangles without area are the segment or point they cover.
    void degenerateTriangles() {
        const Triangle piercing{Vec3(1, 1, -1), Vec3(1, 1, 1), Vec3(1, 1, 0.5f)};
        CHECK_PAIR(kT, piercing, true);
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, 1), Vec3(1, 1, 2), Vec3(1, 1, 3)}), false);
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)}), true);
        CHECK_PAIR(kT, (Triangle{Vec3(1, 1, kTiny), Vec3(1, 1, kTiny), Vec3(1, 1, kTiny)}), false);
        // A segment lying in T's plane, from outside across T's edge.
        CHECK_PAIR(kT, (Triangle{Vec3(-1, 1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)}), true);
        // Segments in space: crossing, skew by one step, collinear touching and apart.
        const Triangle alongX{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 0, 0)};
        CHECK_PAIR(alongX, (Triangle{Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(1, 0, 0)}), true);
        CHECK_PAIR(alongX, (Triangle{Vec3(1, -1, kTiny), Vec3(1, 1, kTiny), Vec3(1, 0, kTiny)}),
                   false);
        const Triangle diagonal{Vec3(0, 0, 0), Vec3(2, 2, 2), Vec3(1, 1, 1)};
        CHECK_PAIR(diagonal, (Triangle{Vec3(2, 2, 2), Vec3(3, 3, 3), Vec3(2, 2, 2)}), true);
        CHECK_PAIR(diagonal, (Triangle{Vec3(up(2), up(2), up(2)), Vec3(3, 3, 3), Vec3(3, 3, 3)}),
                   false);
        // A point and a segment.
        CHECK_PAIR(diagonal,
                   (Triangle{Vec3(0.5f, 0.5f, 0.5f), Vec3(0.5f, 0.5f, 0.5f),
                             Vec3(0.5f, 0.5f, 0.5f)}),
                   true);
        CHECK_PAIR(diagonal,
                   (Triangle{Vec3(0.5f, 0.5f, up(0.5f)), Vec3(0.5f, 0.5f, up(0.5f)),
                             Vec3(0.5f, 0.5f, up(0.5f))}),
                   false);
    }

    // Random triangles on a small integer lattice, where coplanar, touching and degenerate
    // configurations are frequent, against the separating axis test; also moved far from the
    // origin and scaled (exactly, in float), where the double filter cannot decide them.
    void agreesWithSeparatingAxes() {
        std::mt19937 random(12345);
        std::uniform_int_distribution<int> coordinate(0, 4);
        auto draw = [&] {
            ITriangle t;
            do {
                for (IPoint& p : t)
                    for (long long& c : p) c = coordinate(random);
            } while (isZero(normal(t)));
            return t;
        };
        // Every fourth pair coplanar by construction: b's corners are integer combinations of
        // a's corners with weights summing to 1.
        std::uniform_int_distribution<int> weight(-1, 2);
        auto drawInPlaneOf = [&](const ITriangle& a) {
            ITriangle t;
            do {
                for (IPoint& p : t) {
                    const int i = weight(random), j = weight(random);
                    for (int k = 0; k < 3; ++k)
                        p[k] = a[0][k] + i * (a[1][k] - a[0][k]) + j * (a[2][k] - a[0][k]);
                }
            } while (isZero(normal(t)));
            return t;
        };
        int intersecting = 0, coplanarPairs = 0;
        const int pairs = 20000;
        for (int n = 0; n < pairs; ++n) {
            const ITriangle a = draw(), b = n % 4 == 0 ? drawInPlaneOf(a) : draw();
            const bool truth = separatingAxisIntersect(a, b);
            intersecting += truth;
            coplanarPairs +=
                isZero(cross(normal(a), normal(b))) && dot(normal(a), minus(b[0], a[0])) == 0;
            QCOMPARE(intersect(toFloat(a, 1, Vec3::Zero()), toFloat(b, 1, Vec3::Zero())), truth);
            const Vec3 far(1024, -512, 4096);
            QCOMPARE(intersect(toFloat(a, 0.125f, far), toFloat(b, 0.125f, far)), truth);
            if (n % 16 == 0)
                QVERIFY(disagreement(toFloat(a, 1, Vec3::Zero()), toFloat(b, 1, Vec3::Zero()),
                                     truth)
                            .isEmpty());
        }
        // The draw covers both answers and many coplanar pairs.
        QVERIFY(intersecting > pairs / 10 && intersecting < pairs * 9 / 10);
        QVERIFY(coplanarPairs >= pairs / 4);
    }
};

QTEST_GUILESS_MAIN(TestTriangleIntersections)
#include "test_triangle_intersections.moc"
