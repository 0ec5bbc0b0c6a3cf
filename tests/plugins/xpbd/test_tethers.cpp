// The tethers of xpbd (Tethers.h), compiled into the test: update() rebuilds them whenever the
// set of pinned particles changes (a pin moved within one block of the particles or into
// another, one pin more, one fewer, none left) and keeps them while it stays the same: after
// each change, on a 12 x 20 grid (240 particles, several of update()'s blocks of 64), the
// tethers it keeps are those a first build of the cloth makes, anchored to pinned particles.
// The nearest point of the lens two tethers leave a particle is checked against the property
// that defines it: it lies in both balls, and no point of the lens is nearer (for a convex
// set, (p - q) . (r - q) <= 0 for every r in it), over random balls that meet in a circle,
// balls one inside the other, and balls that only touch.

#include "Tethers.h"

#include "GridCloth.h"

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace weft;
using namespace weft::xpbd;

namespace {

// Every particle's anchors, as update() left them.
std::vector<Index> anchors(const Tethers& tethers, std::size_t particles) {
    std::vector<Index> all;
    for (std::size_t p = 0; p < particles; ++p)
        for (int which = 0; which < 2; ++which) all.push_back(tethers.anchor(p, which));
    return all;
}

Tethers::Axis axisOf(const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    Tethers::Axis axis;
    axis.span2 = ab.squaredNorm();
    axis.span = std::sqrt(axis.span2);
    axis.u = axis.span > 0 ? Vec3(ab / axis.span) : Vec3(Vec3::Zero());
    axis.halfInverse = axis.span > 0 ? Real(0.5) / axis.span : Real(0);
    return axis;
}

// A random point of both balls: drawn in the smaller one's bounding box until it is in both.
Vec3 pointInLens(std::mt19937& random, const Vec3& a, double ra, const Vec3& b, double rb) {
    const Vec3& c = ra < rb ? a : b;
    const double r = std::min(ra, rb);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (;;) {
        const Vec3 x =
            c + Vec3(Real(r * unit(random)), Real(r * unit(random)), Real(r * unit(random)));
        if ((x - a).norm() <= ra && (x - b).norm() <= rb) return x;
    }
}

}  // namespace

class TethersTest : public QObject {
    Q_OBJECT

private slots:
    void updateFollowsEveryChangeOfThePins() {
        GridSpec grid;
        grid.rows = 12;
        grid.cols = 20;
        Cloth cloth = test::gridCloth(grid);
        const std::size_t n = cloth.particleCount();
        const Index far = Index(n - 1);
        Tethers tethers;

        // What update() keeps must be what a first build of the same cloth makes: every
        // free particle tethered, to pinned particles only.
        const auto expectAsBuiltAfresh = [&](const char* when) {
            Tethers fresh;
            fresh.update(cloth);
            QVERIFY2(anchors(tethers, n) == anchors(fresh, n), when);
            for (std::size_t p = 0; p < n; ++p) {
                for (int which = 0; which < 2; ++which) {
                    QCOMPARE(tethers.length(p, which), fresh.length(p, which));
                    const Index anchor = tethers.anchor(p, which);
                    QVERIFY2(anchor < 0 || cloth.isPinned(anchor), when);
                }
                QVERIFY2(cloth.isPinned(Index(p)) || tethers.anchor(p, 0) >= 0, when);
            }
        };

        cloth.pin(0);
        tethers.update(cloth);
        QCOMPARE(tethers.count(), n - 1);
        expectAsBuiltAfresh("one pin");

        // The same pins: kept as they are.
        const std::vector<Index> before = anchors(tethers, n);
        tethers.update(cloth);
        QCOMPARE(anchors(tethers, n), before);

        // A pin moved within the first block of 64 particles.
        cloth.unpin(0);
        cloth.pin(5);
        tethers.update(cloth);
        expectAsBuiltAfresh("a pin moved within a block");
        QCOMPARE(tethers.anchor(0, 0), Index(5));

        // One more, in the last block.
        cloth.pin(far);
        tethers.update(cloth);
        expectAsBuiltAfresh("one pin more");
        QCOMPARE(tethers.anchor(std::size_t(far) - 1, 0), far);

        // A pin moved from one block into another.
        cloth.unpin(5);
        cloth.pin(100);
        tethers.update(cloth);
        expectAsBuiltAfresh("a pin moved into another block");
        QCOMPARE(tethers.anchor(0, 0), Index(100));

        // One fewer: the last pin, after which nothing is pinned before it.
        cloth.unpin(far);
        tethers.update(cloth);
        expectAsBuiltAfresh("one pin fewer");
        QCOMPARE(tethers.anchor(std::size_t(far), 0), Index(100));

        // None left: no tethers.
        cloth.unpin(100);
        tethers.update(cloth);
        QCOMPARE(tethers.count(), std::size_t(0));
        QVERIFY(!tethers.active());
    }

    void theNearestPointOfTheLensIsNoFartherThanAnyOther() {
        std::mt19937 random(7);
        std::uniform_real_distribution<double> coordinate(-1, 1), fraction(0.05, 0.95);
        int onA = 0, onB = 0, onCircle = 0;
        for (int trial = 0; trial < 3000; ++trial) {
            const Vec3 a(Real(coordinate(random)), Real(coordinate(random)),
                         Real(coordinate(random)));
            const Vec3 b(Real(coordinate(random)), Real(coordinate(random)),
                         Real(coordinate(random)));
            const double span = double((b - a).norm());
            double ra = 0, rb = 0;
            switch (trial % 3) {
            case 0:  // meeting in a circle: |ra - rb| < span < ra + rb
                ra = span * (0.3 + 0.6 * fraction(random));
                rb = span - ra + span * 0.6 * fraction(random);
                break;
            case 1:  // b's ball inside a's
                rb = span * fraction(random);
                ra = span + rb + span * fraction(random);
                break;
            default:  // touching: a taut edge between two pins
                ra = span * fraction(random);
                rb = span - ra;
                break;
            }
            const Vec3 p = a + Real(1.5) * Vec3(Real(coordinate(random)), Real(coordinate(random)),
                                                Real(coordinate(random)));
            const Real da2 = (p - a).squaredNorm(), db2 = (p - b).squaredNorm();
            if (da2 <= Real(ra * ra) && db2 <= Real(rb * rb)) continue;
            const Vec3 q =
                Tethers::nearestInLens(p, a, Real(ra), da2, b, Real(rb), db2, axisOf(a, b));
            const double tolerance = 1e-5 * std::max(1.0, std::max(ra, rb));
            const double qa = double((q - a).norm()), qb = double((q - b).norm());
            QVERIFY2(qa <= ra + tolerance && qb <= rb + tolerance,
                     qPrintable(QString("trial %1: the point is outside a ball by %2, %3")
                                    .arg(trial)
                                    .arg(qa - ra)
                                    .arg(qb - rb)));
            if (trial % 3 == 2) continue;  // the lens of touching balls is one point
            onA += std::abs(qa - ra) < tolerance && qb < rb - tolerance;
            onB += std::abs(qb - rb) < tolerance && qa < ra - tolerance;
            onCircle += std::abs(qa - ra) < tolerance && std::abs(qb - rb) < tolerance;
            for (int k = 0; k < 40; ++k) {
                const Vec3 r = pointInLens(random, a, ra, b, rb);
                const double side = double((p - q).dot(r - q));
                QVERIFY2(side <= tolerance * double((p - q).norm() + 1),
                         qPrintable(QString("trial %1: a point of the lens is nearer (%2)")
                                        .arg(trial)
                                        .arg(side)));
            }
        }
        // Every part of the lens' surface was the answer many times.
        qInfo("nearest on sphere A %d, on sphere B %d, on the circle %d", onA, onB, onCircle);
        QVERIFY(onA > 100 && onB > 100 && onCircle > 100);
    }
};

QTEST_GUILESS_MAIN(TethersTest)
#include "test_tethers.moc"
