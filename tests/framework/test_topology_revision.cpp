// SpringArrays::topologyRevision, the stamp that spring caches key on: every change of the
// springs through add, remove or clear gives a value never seen before, in this cloth or any
// other, while copies keep it along with the springs they copy.

#include <weft/Cloth.h>

#include <QtTest>
#include <set>

using namespace weft;

class TestTopologyRevision : public QObject {
    Q_OBJECT
private slots:
    void changesWithTheSprings() {
        Cloth cloth;
        for (int p = 0; p < 4; ++p) cloth.addParticle(Vec3(float(p), 0, 0), 1);
        std::set<std::uint64_t> seen{cloth.springs.topologyRevision()};
        auto fresh = [&] { return seen.insert(cloth.springs.topologyRevision()).second; };
        cloth.springs.add(0, 1, 1, 10, 0, SpringKind::Structural);
        QVERIFY(fresh());
        cloth.springs.add(1, 2, 1, 10, 0, SpringKind::Structural);
        QVERIFY(fresh());
        cloth.removeSpring(0);
        QVERIFY(fresh());
        cloth.springs.touchTopology();
        QVERIFY(fresh());
        cloth.springs.clear();
        QVERIFY(fresh());
    }

    void copiesKeepItAndOthersDiffer() {
        Cloth a, b;
        for (int p = 0; p < 3; ++p) {
            a.addParticle(Vec3(float(p), 0, 0), 1);
            b.addParticle(Vec3(float(p), 0, 0), 1);
        }
        a.springs.add(0, 1, 1, 10, 0, SpringKind::Structural);
        b.springs.add(1, 2, 1, 10, 0, SpringKind::Structural);
        // Same count, different springs: different stamps.
        QVERIFY(a.springs.topologyRevision() != b.springs.topologyRevision());
        const Cloth copy = a;
        QCOMPARE(copy.springs.topologyRevision(), a.springs.topologyRevision());
        // Stiffness, damping and rest length are not topology.
        const std::uint64_t before = a.springs.topologyRevision();
        a.springs.stiffness[0] = 20;
        a.springs.restLength[0] = 2;
        QCOMPARE(a.springs.topologyRevision(), before);
    }
};

QTEST_GUILESS_MAIN(TestTopologyRevision)
#include "test_topology_revision.moc"
