// SharpFeatures, the edges and corners a SurfaceCollider keeps the cloth's edges and
// triangles off: a box's 12 edges and 8 corners with their outward normals; and the searches,
// against brute force over random boxes: every edge and corner with a point in the box is
// listed, each once, in the same order for the same query, and anyNear is false only when
// none is there, for long edges (cut into pieces in the search's tree) and short ones alike.

#include <weft/SharpFeatures.h>

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace weft;

namespace {

bool boxesMeet(const Vec3& lowA, const Vec3& highA, const Vec3& lowB, const Vec3& highB) {
    return (lowA.array() <= highB.array()).all() && (lowB.array() <= highA.array()).all();
}

// Whether the segment a-b has a point in the box (slabs, in double).
bool segmentInBox(const Vec3& a, const Vec3& b, const Vec3& low, const Vec3& high) {
    double enter = 0, leave = 1;
    for (int k = 0; k < 3; ++k) {
        const double from = a[k], d = double(b[k]) - a[k];
        if (d == 0) {
            if (from < low[k] || from > high[k]) return false;
            continue;
        }
        double t0 = (low[k] - from) / d, t1 = (high[k] - from) / d;
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
        if (enter > leave) return false;
    }
    return true;
}

}  // namespace

class TestSharpFeatures : public QObject {
    Q_OBJECT

private slots:
    // A box 2 x 1 x 4: edges of those lengths, four each, ending at corners; each edge's
    // normal is square to it, points out along the two axes it is not on, and has the solid
    // behind it; each corner's is its diagonal.
    void aBoxHasTwelveEdgesAndEightCorners() {
        const Vec3 h(1, 0.5f, 2);
        const SharpFeatures box = SharpFeatures::ofBox(h);
        QCOMPARE(box.edges().size(), std::size_t(12));
        QCOMPARE(box.corners().size(), std::size_t(8));
        std::vector<Real> lengths;
        for (const auto& e : box.edges()) {
            lengths.push_back((e.b - e.a).norm());
            QVERIFY(std::abs(e.normal.norm() - 1) < 1e-6f);
            QVERIFY(std::abs(e.normal.dot(e.b - e.a)) < 1e-6f);
            const Vec3 middle = (e.a + e.b) / 2;
            // Out: a step along the normal leaves the box, a step against it enters.
            QVERIFY(((middle + 0.01f * e.normal).cwiseAbs() - h).maxCoeff() > 0);
            QVERIFY(((middle - 0.01f * e.normal).cwiseAbs() - h).maxCoeff() < 0);
            for (const Vec3& end : {e.a, e.b})
                QVERIFY(((end.cwiseAbs() - h).cwiseAbs()).maxCoeff() < 1e-6f);
        }
        std::sort(lengths.begin(), lengths.end());
        for (int k = 0; k < 12; ++k) QCOMPARE(lengths[k], Real(k < 4 ? 1 : k < 8 ? 2 : 4));
        for (const auto& c : box.corners()) {
            QVERIFY(((c.point.cwiseAbs() - h).cwiseAbs()).maxCoeff() < 1e-6f);
            QVERIFY((c.normal - c.point.cwiseSign().normalized()).norm() < 1e-6f);
        }
    }

    void theSearchesMissNothing_data() {
        QTest::addColumn<int>("kind");
        QTest::newRow("a box") << 0;
        QTest::newRow("random edges") << 1;
    }
    void theSearchesMissNothing() {
        QFETCH(int, kind);
        std::mt19937 random(11);
        std::uniform_real_distribution<Real> anywhere(-1, 1), size(0.001f, 0.2f);
        SharpFeatures features = SharpFeatures::ofBox(Vec3(0.9f, 0.3f, 0.6f));
        if (kind == 1) {
            std::vector<SharpFeatures::Edge> edges;
            std::vector<SharpFeatures::Corner> corners;
            for (int k = 0; k < 60; ++k) {
                const Vec3 a(anywhere(random), anywhere(random), anywhere(random));
                // Long and short ones: up to 2 m.
                const Vec3 b = k % 3 == 0
                                   ? Vec3(anywhere(random), anywhere(random), anywhere(random))
                                   : Vec3(a + 0.1f * Vec3(anywhere(random), anywhere(random),
                                                          anywhere(random)));
                edges.push_back({a, b, Vec3::UnitY()});
                corners.push_back({a, Vec3::UnitY()});
            }
            features = SharpFeatures(std::move(edges), std::move(corners));
        }
        int missed = 0, twice = 0, unstable = 0, falseNone = 0;
        for (int q = 0; q < 4000; ++q) {
            const Vec3 centre(anywhere(random), anywhere(random), anywhere(random));
            const Vec3 half(size(random), size(random), size(random));
            const Vec3 low = centre - half, high = centre + half;
            std::vector<std::uint32_t> edges, corners, again;
            features.edgesNear(low, high, edges);
            features.cornersNear(low, high, corners);
            features.edgesNear(low, high, again);
            if (again != edges) ++unstable;
            std::vector<std::uint32_t> sorted = edges;
            std::sort(sorted.begin(), sorted.end());
            if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) ++twice;
            bool any = false;
            for (std::uint32_t k = 0; k < features.edges().size(); ++k) {
                const auto& e = features.edges()[k];
                if (!segmentInBox(e.a, e.b, low, high)) continue;
                any = true;
                if (std::find(edges.begin(), edges.end(), k) == edges.end()) ++missed;
            }
            for (std::uint32_t k = 0; k < features.corners().size(); ++k) {
                const Vec3& p = features.corners()[k].point;
                if (!boxesMeet(p, p, low, high)) continue;
                any = true;
                if (std::find(corners.begin(), corners.end(), k) == corners.end()) ++missed;
            }
            if (any && !features.anyNear(low, high)) ++falseNone;
        }
        QCOMPARE(missed, 0);
        QCOMPARE(twice, 0);
        QCOMPARE(unstable, 0);
        QCOMPARE(falseNone, 0);
    }

    void noFeaturesFindNothing() {
        const SharpFeatures none;
        QVERIFY(none.empty());
        std::vector<std::uint32_t> out;
        none.edgesNear(Vec3::Constant(-1), Vec3::Constant(1), out);
        none.cornersNear(Vec3::Constant(-1), Vec3::Constant(1), out);
        QVERIFY(out.empty());
        QVERIFY(!none.anyNear(Vec3::Constant(-1), Vec3::Constant(1)));
    }
};

QTEST_GUILESS_MAIN(TestSharpFeatures)
#include "test_sharp_features.moc"
