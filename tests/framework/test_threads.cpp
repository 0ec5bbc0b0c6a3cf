// The same scene on 1, 2 and 3 threads gives bit-identical states, for every integrator the
// standard plugins register: a 64 x 64 drape (4096 particles and 23938 springs, enough for
// the particle and spring loops to be split in two) stepped 200 times, positions and
// velocities compared byte for byte; xpbd on a 96 x 96 drape, large enough for its chains
// to be solved in two halves (plugins/xpbd/SpringChains.h); and implicit_euler at its own
// step, with either method.

#include "TestSupport.h"

#include <weft/Registry.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cstring>
#include <memory>

using namespace weft;

namespace {

constexpr int kSize = 64;
// 200 steps, or THREADS_STEPS: the sanitizer presets run fewer, since a race shows within a
// few steps and their builds step ten times slower.
int steps() {
    const int set = qEnvironmentVariableIntValue("THREADS_STEPS");
    return set > 0 ? set : 200;
}
// The bench presets' step with the bench presets' springs: stable for the explicit methods
// (see scenes/bench/README.md).
constexpr double kDt = 2.5e-5;

Scene drapeScene(const std::string& integrator, int size = kSize) {
    Scene scene;
    GridSpec grid;
    grid.rows = grid.cols = size;
    grid.origin = Vec3d(0, 0, 0);
    grid.plane = GridSpec::Plane::XZ;
    scene.cloth.grid = grid;
    scene.cloth.structural = {true, 1000, 0.05};
    scene.cloth.shear = {true, 500, 0.05};
    scene.cloth.bend = {true, 50, 0.01};
    scene.integrator =
        std::dynamic_pointer_cast<Integrator>(test::plugins().create(integrator,
                                                                     ComponentKind::Integrator));
    scene.integrator->params().set("dt", kDt);
    scene.forces.push_back(
        std::dynamic_pointer_cast<Force>(test::plugins().create("springs", ComponentKind::Force)));
    scene.forces.push_back(
        std::dynamic_pointer_cast<Force>(test::plugins().create("gravity", ComponentKind::Force)));
    auto pins =
        std::dynamic_pointer_cast<Constraint>(test::plugins().create("pins",
                                                                     ComponentKind::Constraint));
    pins->params().set("vertices", IntList{0, size - 1});
    scene.constraints.push_back(pins);
    return scene;
}

Cloth run(const std::string& integrator, int threads) {
    Scene scene = drapeScene(integrator);
    Simulation simulation(scene);
    simulation.setThreads(threads);
    for (int s = 0; s < steps(); ++s) simulation.step();
    return simulation.cloth();
}

// xpbd at its own step (1/60 s in 10 substeps), stiff springs, 30 steps.
Cloth runXpbd(int size, int threads) {
    Scene scene = drapeScene("xpbd", size);
    scene.cloth.structural = {true, 1e6, 0.5};
    scene.integrator->params().set("dt", 1.0 / 60.0);
    Simulation simulation(scene);
    simulation.setThreads(threads);
    for (int s = 0; s < 30; ++s) simulation.step();
    return simulation.cloth();
}

// implicit_euler at its own step (1/60 s), stiff springs, 8 steps, with `method`: the spring
// graph preconditioner's serial solve and BDF2's history between the threads' loops.
Cloth runImplicit(const std::string& method, int threads) {
    Scene scene = drapeScene("implicit_euler");
    scene.cloth.structural = {true, 1e5, 0.5};
    scene.integrator->params().set("dt", 1.0 / 60.0);
    scene.integrator->params().set("method", method);
    scene.integrator->params().set("tolerance", 0.1);
    Simulation simulation(scene);
    simulation.setThreads(threads);
    for (int s = 0; s < 8; ++s) simulation.step();
    return simulation.cloth();
}

bool sameBytes(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

}  // namespace

class TestThreads : public QObject {
    Q_OBJECT
private slots:
    void everyIntegratorIsBitIdentical_data() {
        QTest::addColumn<QString>("integrator");
        const auto integrators = test::plugins().components(ComponentKind::Integrator);
        // At least the seed's two methods; any integrator a plugin adds is covered as well.
        QVERIFY(integrators.size() >= 2);
        for (const ComponentInfo* info : integrators)
            QTest::newRow(info->type.c_str()) << QString::fromStdString(info->type);
    }

    void everyIntegratorIsBitIdentical() {
        QFETCH(QString, integrator);
        const std::string type = integrator.toStdString();
        const Cloth one = run(type, 1);
        // The run did something: after 200 steps of 25 us a free particle has fallen
        // g t^2 / 2 = 9.81 * (0.005 s)^2 / 2 = 0.12 mm, so a comparison of unmoved cloths
        // cannot pass by accident. Asked: at least 40 % of that fall, whatever the steps.
        const double t = steps() * kDt;
        double moved = 0;
        for (std::size_t p = 0; p < one.particleCount(); ++p)
            moved = std::max(moved, double((one.x[p] - one.restX[p]).norm()));
        QVERIFY2(moved > 0.4 * 9.81 * t * t / 2,
                 qPrintable(QString("largest displacement %1 m").arg(moved)));
        for (int threads : {2, 3}) {
            const Cloth other = run(type, threads);
            QVERIFY2(sameBytes(one.x, other.x),
                     qPrintable(QString("positions, %1 threads").arg(threads)));
            QVERIFY2(sameBytes(one.v, other.v),
                     qPrintable(QString("velocities, %1 threads").arg(threads)));
        }
    }

    void implicitEulerAtItsOwnStepIsBitIdentical() {
        for (const char* method : {"backward_euler", "bdf2"}) {
            const Cloth one = runImplicit(method, 1);
            double moved = 0;
            for (std::size_t p = 0; p < one.particleCount(); ++p)
                moved = std::max(moved, double((one.x[p] - one.restX[p]).norm()));
            // 8 steps of 1/60 s: the free corner has fallen by centimetres.
            QVERIFY2(moved > 0.01, qPrintable(QString("largest displacement %1 m").arg(moved)));
            for (int threads : {2, 3}) {
                const Cloth other = runImplicit(method, threads);
                QVERIFY2(sameBytes(one.x, other.x),
                         qPrintable(QString("%1: positions, %2 threads").arg(method).arg(threads)));
                QVERIFY2(
                    sameBytes(one.v, other.v),
                    qPrintable(QString("%1: velocities, %2 threads").arg(method).arg(threads)));
            }
        }
    }

    void xpbdSplitChainsAreBitIdentical() {
        const Cloth one = runXpbd(96, 1);
        double moved = 0;
        for (std::size_t p = 0; p < one.particleCount(); ++p)
            moved = std::max(moved, double((one.x[p] - one.restX[p]).norm()));
        QVERIFY2(moved > 0.1, qPrintable(QString("largest displacement %1 m").arg(moved)));
        for (int threads : {2, 3}) {
            const Cloth other = runXpbd(96, threads);
            QVERIFY2(sameBytes(one.x, other.x),
                     qPrintable(QString("positions, %1 threads").arg(threads)));
            QVERIFY2(sameBytes(one.v, other.v),
                     qPrintable(QString("velocities, %1 threads").arg(threads)));
        }
    }
};

QTEST_GUILESS_MAIN(TestThreads)
#include "test_threads.moc"
