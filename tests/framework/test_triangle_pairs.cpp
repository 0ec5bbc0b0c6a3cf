// intersectingTrianglePairs on whole cloths: flat sheets have none, a folded sheet with one
// vertex pushed through the layer below has exactly the pairs that geometry implies, and the
// broad phase finds the same pairs as testing every pair on random triangle soups.

#include <weft/ClothBuilder.h>
#include <weft/TriangleIntersections.h>

#include <Eigen/Geometry>
#include <QElapsedTimer>
#include <QtTest>
#include <cmath>
#include <random>

using namespace weft;

namespace {

Cloth grid(int rows, int cols, double width, double height) {
    GridSpec spec;
    spec.rows = rows;
    spec.cols = cols;
    spec.width = width;
    spec.height = height;
    spec.origin = Vec3d(0, 0, 0);
    spec.plane = GridSpec::Plane::XZ;
    return buildGridGeometry(spec);
}

bool shareVertex(const std::array<Index, 3>& s, const std::array<Index, 3>& t) {
    for (Index i : s)
        if (i == t[0] || i == t[1] || i == t[2]) return true;
    return false;
}

std::vector<TrianglePair> allPairs(const Cloth& cloth) {
    std::vector<TrianglePair> pairs;
    const auto& t = cloth.triangles.v;
    const auto& x = cloth.x;
    for (std::size_t s = 0; s < t.size(); ++s)
        for (std::size_t u = s + 1; u < t.size(); ++u)
            if (!shareVertex(t[s], t[u]) && trianglesIntersect(x[t[s][0]], x[t[s][1]], x[t[s][2]],
                                                               x[t[u][0]], x[t[u][1]], x[t[u][2]]))
                pairs.push_back({Index(s), Index(u)});
    return pairs;
}

// Triangles scattered in a 4 m box with coordinates on a 1/8 m lattice (so that planes,
// touching boxes and shared positions are frequent); some reuse vertices of earlier ones,
// some are degenerate, and `large` of them span the whole box.
Cloth soup(unsigned seed, int triangles, int large) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> cell(0, 32), offset(-4, 4), percent(0, 99);
    auto lattice = [](int k) { return float(k) / 8.0f; };
    Cloth cloth;
    for (int n = 0; n < triangles; ++n) {
        const bool spanning = n < large;
        const int cx = cell(random), cy = cell(random), cz = cell(random);
        std::array<Index, 3> corners;
        for (Index& corner : corners) {
            if (cloth.particleCount() > 0 && percent(random) < 25) {
                std::uniform_int_distribution<Index> existing(0, Index(cloth.particleCount()) - 1);
                corner = existing(random);
                continue;
            }
            const Vec3 p =
                spanning ? Vec3(lattice(cell(random)), lattice(cell(random)), lattice(cell(random)))
                         : Vec3(lattice(cx + offset(random)), lattice(cy + offset(random)),
                                lattice(cz + offset(random)));
            corner = cloth.addParticle(p, 1);
        }
        cloth.triangles.add(corners[0], corners[1], corners[2]);
    }
    return cloth;
}

// A strip folded over itself: columns 0..5 lie at y = 0 (x = column), columns 6..10 come back
// over them at y = 1 (x = 10 - column), and the fold between columns 5 and 6 is a slanted
// band. Rows run along z, 1 m apart. Layers and band meet only along shared grid lines.
Cloth foldedSheet() {
    Cloth cloth = grid(6, 11, 10, 5);
    for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 11; ++c) {
            const Index p = r * 11 + c;
            cloth.x[p] = c <= 5 ? Vec3(float(c), 0, float(r)) : Vec3(float(10 - c), 1, float(r));
        }
    }
    return cloth;
}

}  // namespace

class TestTrianglePairs : public QObject {
    Q_OBJECT
private slots:
    // Neighbouring triangles of a sheet touch only through shared vertices: none counts,
    // whether the sheet lies in a coordinate plane or, rounded to float, in a tilted one.
    void flatSheetsHaveNone() {
        Cloth cloth = grid(48, 48, 2, 2);
        QCOMPARE(cloth.triangles.size(), std::size_t(4418));
        QElapsedTimer timer;
        timer.start();
        QCOMPARE(countIntersectingTrianglePairs(cloth), std::size_t(0));
        const qint64 flatMs = timer.elapsed();
        const Eigen::AngleAxisf turn(0.7f, Vec3(1, 2, 3).normalized());
        for (Vec3& p : cloth.x) p = turn * p + Vec3(0.3f, -1.2f, 5);
        timer.restart();
        QCOMPARE(countIntersectingTrianglePairs(cloth), std::size_t(0));
        const qint64 tiltedMs = timer.elapsed();
        qInfo("48 x 48 sheet: %lld ms flat, %lld ms tilted", flatMs, tiltedMs);
        // Milliseconds; the bound leaves room for a loaded machine and sanitizer builds.
        QVERIFY(flatMs < 2000 && tiltedMs < 2000);
    }

    void foldedSheetWithAPushedVertex() {
        Cloth cloth = foldedSheet();
        QCOMPARE(countIntersectingTrianglePairs(cloth), std::size_t(0));

        // The upper layer's vertex at row 2, column 8 (above x = 2, z = 2) pushed 0.05 m
        // below the lower layer, under the middle of the lower triangle L with corners at
        // (x, z) = (1, 2), (1, 3), (2, 3).
        const Index pushed = 2 * 11 + 8;
        const Index l0 = 2 * 11 + 1, l1 = 3 * 11 + 1, l2 = 3 * 11 + 2;
        Index lower = -1;
        std::vector<Index> around;  // the triangles around the pushed vertex
        for (std::size_t t = 0; t < cloth.triangles.size(); ++t) {
            const auto& v = cloth.triangles.v[t];
            if (std::find(v.begin(), v.end(), pushed) != v.end()) around.push_back(Index(t));
            std::array<Index, 3> sorted = v;
            std::sort(sorted.begin(), sorted.end());
            if (sorted == std::array<Index, 3>{l0, l1, l2}) lower = Index(t);
        }
        QVERIFY(lower >= 0);
        QCOMPARE(around.size(), std::size_t(6));
        const Vec3 middle = (cloth.x[l0] + cloth.x[l1] + cloth.x[l2]) / 3;
        cloth.x[pushed] = Vec3(middle.x(), -0.05f, middle.z());
        // Each triangle around the vertex now runs from y = 1 down to y = -0.05 and crosses
        // y = 0 within 0.05 / 1.05 of its length from the tip: at most 0.12 m from it, inside L
        // (whose middle is 0.23 m from its edges). Nothing else lies below y = 1 there.
        std::vector<TrianglePair> expected;
        for (Index t : around) expected.push_back({std::min(t, lower), std::max(t, lower)});
        std::sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) {
            return a.first != b.first ? a.first < b.first : a.second < b.second;
        });
        const std::vector<TrianglePair> found = intersectingTrianglePairs(cloth);
        QCOMPARE(found.size(), std::size_t(6));
        QVERIFY(found == expected);
        QCOMPARE(countIntersectingTrianglePairs(cloth), std::size_t(6));
        QVERIFY(allPairs(cloth) == expected);
    }

    void broadPhaseAgreesWithAllPairs() {
        struct Case {
            unsigned seed;
            int triangles, large;
        };
        for (const Case& c : {Case{1, 1500, 0}, Case{2, 1500, 12}, Case{3, 400, 40}}) {
            const Cloth cloth = soup(c.seed, c.triangles, c.large);
            const std::vector<TrianglePair> expected = allPairs(cloth);
            const std::vector<TrianglePair> found = intersectingTrianglePairs(cloth);
            QVERIFY2(found == expected, qPrintable(QString("seed %1: %2 pairs found, %3 expected")
                                                       .arg(c.seed)
                                                       .arg(found.size())
                                                       .arg(expected.size())));
            // A soup dense enough to matter.
            QVERIFY(expected.size() > std::size_t(c.triangles / 10));
        }
    }

    // A triangle with a non-finite corner has no place to be tested at; the others still are.
    void nonFiniteTrianglesAreLeftOut() {
        Cloth cloth;
        for (const Vec3& p : {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0), Vec3(1, 1, -1),
                              Vec3(1, 1, 1), Vec3(3, 3, 0), Vec3(NAN, 0, 0)})
            cloth.addParticle(p, 1);
        cloth.triangles.add(0, 1, 2);
        cloth.triangles.add(3, 4, 5);
        cloth.triangles.add(6, 4, 5);
        QCOMPARE(countIntersectingTrianglePairs(cloth), std::size_t(1));
        QVERIFY(intersectingTrianglePairs(cloth) == (std::vector<TrianglePair>{{0, 1}}));
        QCOMPARE(countIntersectingTrianglePairs(Cloth{}), std::size_t(0));
    }

    // A 256 x 256 sheet (130 050 triangles) in waves: still none, in well under a second.
    void largeSheet() {
        Cloth cloth = grid(256, 256, 4, 4);
        for (Vec3& p : cloth.x) p.y() = 0.2f * std::sin(3 * p.x()) * std::cos(2 * p.z());
        QElapsedTimer timer;
        timer.start();
        QCOMPARE(countIntersectingTrianglePairs(cloth), std::size_t(0));
        qInfo("256 x 256 sheet: %lld ms", timer.elapsed());
        QVERIFY(timer.elapsed() < 10000);
    }
};

QTEST_GUILESS_MAIN(TestTrianglePairs)
#include "test_triangle_pairs.moc"
