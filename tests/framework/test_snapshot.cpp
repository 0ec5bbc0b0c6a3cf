// Simulation::snapshot and restore: a run taken back to an earlier step and stepped on gives
// the same bits as the run that went through that step the first time, on scenes that keep
// state besides the cloth (pins released by an event and moved along a path, tearing, a
// turning ball's pose, self-collision's broad phase); and a snapshot of a step that nothing
// changed shares the cloth's springs and triangles with the one before.

#include "TestSupport.h"

#include <weft/Registry.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cstring>

using namespace weft;

namespace {

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

QString difference(const Simulation& a, const Simulation& b) {
    const Cloth& x = a.cloth();
    const Cloth& y = b.cloth();
    if (a.steps() != b.steps()) return "steps";
    const double ta = a.time(), tb = b.time();
    if (std::memcmp(&ta, &tb, sizeof(double)) != 0) return "time";
    if (!sameBytes(x.x, y.x)) return "positions";
    if (!sameBytes(x.v, y.v)) return "velocities";
    if (!sameBytes(x.invMass, y.invMass)) return "inverse masses";
    if (!sameBytes(x.springs.i, y.springs.i) || !sameBytes(x.springs.j, y.springs.j))
        return "springs";
    if (x.removedSprings != y.removedSprings) return "torn springs";
    if (x.triangles.v != y.triangles.v) return "triangles";
    return {};
}

Scene load(const std::string& name) { return loadScene(test::scenePath(name), test::plugins()); }

}  // namespace

class SnapshotTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void resumesBitForBit_data() {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<double>("eventAt");  // the scene's first event moved there (< 0: kept)
        QTest::addColumn<int>("saveAt");
        QTest::addColumn<int>("steps");
        // The default scene's pins released at 0.2 s, saved before and resumed across it.
        QTest::newRow("default") << "default.yaml" << 0.2 << 8 << 30;
        // The right pins on the move from 0.5 s and the cloth tearing: saved during the move.
        QTest::newRow("tearing") << "tearing.yaml" << -1.0 << 50 << 100;
        // A turning ball (its pose) and self-collision's lists.
        QTest::newRow("turning_ball") << "turning_ball.yaml" << -1.0 << 15 << 35;
    }
    void resumesBitForBit() {
        QFETCH(QString, scene);
        QFETCH(double, eventAt);
        QFETCH(int, saveAt);
        QFETCH(int, steps);
        Scene first = load(scene.toStdString());
        if (eventAt >= 0) first.events.at(0).at = eventAt;
        Simulation original(first);
        SimulationSnapshot saved, previous;
        for (int s = 0; s < steps; ++s) {
            if (s == saveAt - 1) previous = original.snapshot();
            if (s == saveAt) saved = original.snapshot(&previous);
            original.step();
        }
        if (scene == "tearing.yaml") QVERIFY(original.cloth().removedSprings > 0);

        // The same simulation taken back and stepped on.
        original.restore(saved);
        QCOMPARE(original.steps(), std::int64_t(saveAt));
        Scene again = load(scene.toStdString());
        if (eventAt >= 0) again.events.at(0).at = eventAt;
        Simulation fresh(again);
        for (int s = 0; s < saveAt; ++s) fresh.step();
        QVERIFY2(difference(original, fresh).isEmpty(), qPrintable(difference(original, fresh)));
        for (int s = saveAt; s < steps; ++s) {
            original.step();
            fresh.step();
        }
        QVERIFY2(difference(original, fresh).isEmpty(),
                 qPrintable("after resuming: " + difference(original, fresh)));
    }

    void restoresIntoAnotherSimulationOfTheScene() {
        // A copy of the scene (the editor's cache export) takes the states by name.
        Scene a = load("tearing.yaml");
        Simulation original(a);
        for (int s = 0; s < 40; ++s) original.step();
        const SimulationSnapshot saved = original.snapshot();
        Scene b = load("tearing.yaml");
        Simulation copy(b);
        copy.restore(saved);
        for (int s = 0; s < 30; ++s) {
            original.step();
            copy.step();
        }
        QVERIFY2(difference(original, copy).isEmpty(), qPrintable(difference(original, copy)));
    }

    void sharesWhatDidNotChange() {
        Scene scene = load("falling.yaml");
        Simulation simulation(scene);
        simulation.step();
        const SimulationSnapshot first = simulation.snapshot();
        simulation.step();
        const SimulationSnapshot second = simulation.snapshot(&first);
        QCOMPARE(second.shape.get(), first.shape.get());
        QVERIFY(second.bytesBeyond(&first) < second.bytes() / 2);
        const std::size_t n = simulation.cloth().particleCount();
        QVERIFY(second.bytesBeyond(&first) >= n * (2 * sizeof(Vec3) + sizeof(Real)));
        QCOMPARE(second.cloth().x.size(), n);
    }
};

QTEST_GUILESS_MAIN(SnapshotTest)
#include "test_snapshot.moc"
