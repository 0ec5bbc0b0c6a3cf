// The tethers of xpbd (Tethers.h), compiled into the test: update() rebuilds them whenever the
// set of pinned particles changes (a pin moved within one block of the particles or into
// another, one pin more, one fewer, none left) and keeps them while it stays the same: after
// each change, on a 12 x 20 grid (240 particles, several of update()'s blocks of 64), the
// tethers it keeps are those a first build of the cloth makes, anchored to pinned particles.
// The nearest point of the lens two tethers leave a particle is checked against the property
// that defines it: it lies in both balls, and no point of the lens is nearer (for a convex
// set, (p - q) . (r - q) <= 0 for every r in it), over random balls that meet in a circle,
// balls one inside the other, and balls that only touch.
// A block of particles that share their anchors is projected side by side (LensBlock): each
// lane's answer must be nearestInLens's to the bit, over random blocks of every case (and
// each lane's anchors in either order), and projectRange must leave every particle of a
// hanging grid where the rules for one particle put it, whatever ranges it is given.

#include "Tethers.h"

#include "LensBlock.h"

#include "GridCloth.h"

#include <QtTest>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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

bool sameBits(const Vec3& p, const Vec3& q) {
    for (int k = 0; k < 3; ++k)
        if (std::bit_cast<std::uint32_t>(p[k]) != std::bit_cast<std::uint32_t>(q[k])) return false;
    return true;
}

// Where the rules for one particle put p (Tethers::projectRange's, through the public
// function): onto its one tether's sphere, onto the nearer sphere where the pins are further
// apart than both tethers reach, else the nearest point of the lens.
Vec3 projectedAlone(const Tethers& tethers, const std::vector<Vec3>& x, std::size_t p,
                    const Tethers::Axis& axis) {
    const Index a = tethers.anchor(p, 0), b = tethers.anchor(p, 1);
    if (a < 0) return x[p];
    const Real ra = tethers.length(p, 0), da2 = (x[p] - x[a]).squaredNorm();
    const auto onA = [&] {
        return da2 > ra * ra ? Vec3(x[a] + (x[p] - x[a]) * (ra / std::sqrt(da2))) : x[p];
    };
    if (b < 0) return onA();
    const Real rb = tethers.length(p, 1), db2 = (x[p] - x[b]).squaredNorm();
    if (da2 <= ra * ra && db2 <= rb * rb) return x[p];
    if (axis.span > ra + rb) return onA();
    return Tethers::nearestInLens(x[p], x[a], ra, da2, x[b], rb, db2, axis);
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

    void aBlockSideBySideGivesEachParticlesAnswerToTheBit() {
        std::mt19937 random(11);
        std::uniform_real_distribution<double> coordinate(-1, 1), fraction(0.02, 0.98);
        constexpr std::size_t N = LensBlock::kSize;
        int compared = 0, scalar = 0, onA = 0, onB = 0, onCircle = 0;
        for (int trial = 0; trial < 4000; ++trial) {
            // Pins a unit apart or, as in a drape, two metres apart with tethers from a few
            // millimetres to several metres.
            const bool drape = trial % 2 == 1;
            const Vec3 a(Real(coordinate(random)), Real(coordinate(random)),
                         Real(coordinate(random)));
            const Vec3 b = drape ? Vec3(a + Vec3(2, 0, 0))
                                 : Vec3(Real(coordinate(random)), Real(coordinate(random)),
                                        Real(coordinate(random)));
            const double span = double((b - a).norm());
            const Tethers::Axis ab = axisOf(a, b), ba = axisOf(b, a);
            LensBlock lens;
            for (std::size_t i = 0; i < N; ++i) {
                double r1 = 0, r2 = 0;
                switch ((trial + int(i)) % 5) {
                case 0:
                case 1:  // meeting in a circle
                    r1 = span * (0.3 + 0.6 * fraction(random));
                    r2 = span - r1 + span * 0.6 * fraction(random);
                    break;
                case 2:  // one ball inside the other
                    r2 = span * fraction(random);
                    r1 = span + r2 + span * fraction(random);
                    break;
                case 3:  // touching, or nearly: a taut edge between two pins
                    r1 = span * fraction(random);
                    r2 = (span - r1) * (1 + 1e-6 * coordinate(random));
                    break;
                default:  // the pins further apart than both reach
                    r1 = span * 0.5 * fraction(random);
                    r2 = span * 0.5 * fraction(random);
                    break;
                }
                const Vec3 p = a + Real(drape ? 2.5 : 1.5) * Vec3(Real(coordinate(random)),
                                                                  Real(coordinate(random)),
                                                                  Real(coordinate(random)));
                lens.x[i] = p.x();
                lens.y[i] = p.y();
                lens.z[i] = p.z();
                lens.ra[i] = Real(r1);
                lens.rb[i] = Real(r2);
                lens.swapped[i] = random() % 2;
            }
            const LensBlock before = lens;
            const std::size_t outside = lens.findOutside(a, b);
            lens.project(a, b, ab);
            std::size_t counted = 0;
            for (std::size_t i = 0; i < N; ++i) {
                const Vec3 p(before.x[i], before.y[i], before.z[i]);
                // The lane's first anchor and its axis.
                const bool swapped = before.swapped[i];
                const Vec3& first = swapped ? b : a;
                const Vec3& second = swapped ? a : b;
                const Tethers::Axis& axis = swapped ? ba : ab;
                const Real ra = before.ra[i], rb = before.rb[i];
                const Real da2 = (p - first).squaredNorm(), db2 = (p - second).squaredNorm();
                const bool out = !(da2 <= ra * ra && db2 <= rb * rb);
                QCOMPARE(bool(lens.outside[i]), out);
                counted += out;
                const Real t = (axis.span2 + ra * ra - rb * rb) * axis.halfInverse;
                const bool usualLens = !(axis.span > ra + rb) && ra * ra - t * t > 0;
                QCOMPARE(bool(lens.needsScalar[i]), !usualLens);
                if (!out || !usualLens) continue;
                const Vec3 q = Tethers::nearestInLens(p, first, ra, da2, second, rb, db2, axis);
                const Vec3 side(lens.x[i], lens.y[i], lens.z[i]);
                QVERIFY2(sameBits(side, q),
                         qPrintable(QString("trial %1, lane %2: (%3, %4, %5) side by side, "
                                            "(%6, %7, %8) alone")
                                        .arg(trial)
                                        .arg(i)
                                        .arg(double(side.x()), 0, 'g', 9)
                                        .arg(double(side.y()), 0, 'g', 9)
                                        .arg(double(side.z()), 0, 'g', 9)
                                        .arg(double(q.x()), 0, 'g', 9)
                                        .arg(double(q.y()), 0, 'g', 9)
                                        .arg(double(q.z()), 0, 'g', 9)));
                ++compared;
                const double qa = double((q - first).norm()), qb = double((q - second).norm());
                const double tolerance = 1e-5 * std::max(1.0, std::max(double(ra), double(rb)));
                const bool onSphereA = std::abs(qa - ra) < tolerance;
                const bool onSphereB = std::abs(qb - rb) < tolerance;
                onA += onSphereA && !onSphereB;
                onB += onSphereB && !onSphereA;
                onCircle += onSphereA && onSphereB;
            }
            QCOMPARE(outside, counted);
            for (std::size_t i = 0; i < N; ++i) scalar += lens.needsScalar[i] && lens.outside[i];
        }
        qInfo("%d lanes compared (on sphere A %d, on B %d, on the circle %d), %d left to the "
              "scalar code",
              compared, onA, onB, onCircle, scalar);
        QVERIFY(onA > 1000 && onB > 1000 && onCircle > 1000 && scalar > 1000);
    }

    void projectRangeMovesEachParticleAsTheRulesForOneDo() {
        // A hanging grid: pins at the two top corners, so that every row of 64 but the first
        // is a block whose particles share the two anchors, nearer one first on either side;
        // then with a third pin, at a bottom corner, nearer than a top one to all but the top
        // rows' particles, which leaves blocks of both kinds; then with one pin alone.
        GridSpec grid;
        grid.rows = 100;
        grid.cols = 64;
        grid.height = 6;  // m: the top pins nearer each other than the bottom corner to most
        Cloth cloth = test::gridCloth(grid);
        const std::size_t n = cloth.particleCount();
        cloth.pin(0);
        cloth.pin(Index(grid.cols - 1));
        Tethers tethers;
        tethers.update(cloth);
        QCOMPARE(tethers.blocksSharingAnchors(), std::size_t(grid.rows - 1));
        std::mt19937 random(5);
        std::normal_distribution<double> push(0, 0.2);
        for (int round = 0; round < 8; ++round) {
            if (round == 4) {
                cloth.pin(Index(n - 1));
                tethers.update(cloth);
                const std::size_t shared = tethers.blocksSharingAnchors();
                QVERIFY2(shared > 5 && shared < std::size_t(grid.rows - 5),
                         qPrintable(QString("%1 blocks share their anchors").arg(shared)));
            }
            if (round == 6) {  // one pin left: a tether each, none side by side
                cloth.unpin(Index(grid.cols - 1));
                cloth.unpin(Index(n - 1));
                tethers.update(cloth);
                QCOMPARE(tethers.blocksSharingAnchors(), std::size_t(0));
                QCOMPARE(tethers.anchor(n - 1, 1), Index(-1));
            }
            // Pulled down and sideways, most particles beyond their tethers, some not; the
            // pins moved apart in one round, beyond what the top row's tethers reach.
            Cloth moved = cloth;
            if (round == 3 || round == 5) moved.x[std::size_t(grid.cols - 1)].x() += Real(0.5);
            if (round == 7) moved.x[0].y() += Real(0.3);  // the one pin moved
            for (std::size_t p = 0; p < n; ++p)
                if (!moved.isPinned(Index(p)))
                    moved.x[p] +=
                        Vec3(Real(push(random)), Real(-std::abs(push(random)) * (round % 4)),
                             Real(push(random)));
            tethers.measureAxes(moved);
            std::vector<Vec3> expected(n);
            for (std::size_t p = 0; p < n; ++p) {
                const Index a = tethers.anchor(p, 0), b = tethers.anchor(p, 1);
                const Tethers::Axis axis =
                    a >= 0 && b >= 0 ? axisOf(moved.x[a], moved.x[b]) : Tethers::Axis{};
                expected[p] = projectedAlone(tethers, moved.x, p, axis);
            }
            std::size_t changed = 0;
            for (std::size_t p = 0; p < n; ++p) changed += !sameBits(expected[p], moved.x[p]);
            QVERIFY2(changed > n / 2,
                     qPrintable(QString("round %1: %2 moved").arg(round).arg(changed)));
            // The whole range, and ranges cut through the blocks.
            for (const std::vector<std::size_t>& cuts :
                 {std::vector<std::size_t>{0, n}, std::vector<std::size_t>{0, 100, 1000, 1024, n},
                  std::vector<std::size_t>{0, 63, 65, 129, n - 1, n}}) {
                Cloth projected = moved;
                for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
                    tethers.projectRange(projected, cuts[k], cuts[k + 1]);
                for (std::size_t p = 0; p < n; ++p)
                    QVERIFY2(sameBits(projected.x[p], expected[p]),
                             qPrintable(QString("round %1, %2 ranges: particle %3")
                                            .arg(round)
                                            .arg(cuts.size() - 1)
                                            .arg(p)));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TethersTest)
#include "test_tethers.moc"
