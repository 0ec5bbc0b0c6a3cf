// The tethers of xpbd (Tethers.h), compiled into the test: update() rebuilds them whenever the
// set of pinned particles changes (a pin moved within one block of the particles or into
// another, one pin more, one fewer, none left) and keeps them while it stays the same: after
// each change, on a 12 x 20 grid (240 particles, several of update()'s blocks of 64), the
// tethers it keeps are those a first build of the cloth makes, anchored to pinned particles.

#include "Tethers.h"

#include <weft/ClothBuilder.h>

#include <QtTest>
#include <vector>

using namespace weft;
using namespace weft::xpbd;

namespace {

Cloth gridCloth(const GridSpec& grid) {
    ClothSpec spec;
    spec.grid = grid;
    Cloth cloth = buildGridGeometry(grid);
    addGridSprings(cloth, grid, spec);
    cloth.mass.assign(cloth.particleCount(), 1);
    cloth.invMass.assign(cloth.particleCount(), 1);
    return cloth;
}

// Every particle's anchors, as update() left them.
std::vector<Index> anchors(const Tethers& tethers, std::size_t particles) {
    std::vector<Index> all;
    for (std::size_t p = 0; p < particles; ++p)
        for (int which = 0; which < 2; ++which) all.push_back(tethers.anchor(p, which));
    return all;
}

}  // namespace

class TethersTest : public QObject {
    Q_OBJECT

private slots:
    void updateFollowsEveryChangeOfThePins() {
        GridSpec grid;
        grid.rows = 12;
        grid.cols = 20;
        Cloth cloth = gridCloth(grid);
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
};

QTEST_GUILESS_MAIN(TethersTest)
#include "test_tethers.moc"
