// The xpbd plugin against statics and the discrete scheme: a hanging chain settles at the
// stretch its springs' compliance gives, scaled by the springs force's stiffness_scale, and
// at none with tethers on; free fall follows the substeps' closed form; pins hold, move with
// their actions and colliders act within the step; springs torn between steps leave the
// constraints; the chains cover every spring once.

#include "CreateComponent.h"
#include "IntegratorStages.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <QtTest>
#include <cmath>
#include <memory>

using namespace weft;
using test::create;

namespace {

constexpr int kMasses = 10;
constexpr double kMass = 0.1, kStiffness = 1000, kRest = 0.1, kG = 9.81;

// The chain of the seed issue as a scene: an 11 x 2 grid whose own springs are off, two
// chains of 10 springs (k = 1000 N/m, L0 = 0.1 m) authored down its columns, 0.1 kg at each
// vertex, the top pair pinned. Statics: spring s (from the top) carries (N - s + 1) m g and
// stretches by (N - s + 1) m g / k; the chain by (m g / k) N (N + 1) / 2 = 5.3955 cm.
Scene chainScene(const std::string& integrator) {
    Scene scene;
    GridSpec grid;
    grid.rows = kMasses + 1;
    grid.cols = 2;
    grid.width = 0.5;
    grid.height = kRest * kMasses;
    grid.origin = Vec3d(0, 0, 0);
    scene.cloth.grid = grid;
    scene.cloth.structural.enabled = false;
    scene.cloth.shear.enabled = false;
    scene.cloth.bend.enabled = false;
    for (int r = 0; r < kMasses; ++r)
        for (int c = 0; c < 2; ++c) {
            AuthoredSpring spring;
            spring.i = gridIndex(grid, r, c);
            spring.j = gridIndex(grid, r + 1, c);
            spring.stiffness = kStiffness;
            spring.restLength = kRest;
            scene.cloth.springList.push_back(spring);
        }
    scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
    scene.cloth.mass.value = kMass;
    scene.integrator = create<Integrator>(integrator);
    scene.forces.push_back(create<Force>("springs"));
    scene.forces.push_back(create<Force>("gravity"));
    auto pins = create<Constraint>("pins");
    pins->params().set("vertices", IntList{0, 1});
    scene.constraints.push_back(pins);
    return scene;
}

// Elongation of the chain down column `col` of the chain scene.
double elongation(const Cloth& cloth, int col) {
    const Index top = col, bottom = Index(kMasses * 2 + col);
    return double(cloth.x[top].y() - cloth.x[bottom].y()) - kMasses * kRest;
}

void runSeconds(Simulation& simulation, double seconds) {
    const long steps = std::lround(seconds / simulation.timeStep());
    for (long s = 0; s < steps; ++s) simulation.step();
}

}  // namespace

class TestXpbd : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("xpbd").ends_with("weft_xpbd.so"));
        auto integrator = create<Integrator>("xpbd");
        const ParameterSet& params = integrator->params();
        for (const Parameter& p : params.all()) QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(params.getReal("dt"), 1.0 / 60.0);
        QVERIFY(params.getInt("substeps") > 1);
        QCOMPARE(params.getInt("iterations"), std::int64_t(1));
        QCOMPARE(params.getBool("tethers"), true);
        QCOMPARE(params.getReal("damping_rate"), 0.0);
        // It runs the constraints and colliders inside its iterations, so the Simulation
        // does not run them again after it.
        const StepContext::Trace stages = test::stagesRunBy(*integrator);
        QVERIFY(stages.projected && stages.resolved);
        QVERIFY_THROWS_EXCEPTION(ParameterError,
                                 integrator->params().set("iterations", std::int64_t(0)));
    }

    // Compliance 1/k makes each constraint the spring k: with tethers off the chain settles
    // at the statics of its springs (within 1 %), every spring at its own load, the top one
    // carrying N m g = 9.81 N. The springs force is not applied besides the constraints:
    // applied twice, the chain would stretch half as much.
    // With more iterations per substep the multipliers accumulate (XPBD's lambda) and the
    // statics are the same.
    void hangingChainSettlesAtItsStaticStretch_data() {
        QTest::addColumn<int>("iterations");
        QTest::newRow("1 iteration") << 1;
        QTest::newRow("3 iterations") << 3;
    }

    void hangingChainSettlesAtItsStaticStretch() {
        QFETCH(int, iterations);
        Scene scene = chainScene("xpbd");
        scene.integrator->params().set("tethers", false);
        scene.integrator->params().set("damping_rate", 10.0);
        scene.integrator->params().set("iterations", std::int64_t(iterations));
        Simulation simulation(scene);
        runSeconds(simulation, 4.0);
        const Cloth& cloth = simulation.cloth();
        const double unit = kMass * kG / kStiffness;
        const double expected = unit * kMasses * (kMasses + 1) / 2;
        QVERIFY(std::abs(expected - 0.053955) < 1e-6);
        for (int col = 0; col < 2; ++col) {
            const double measured = elongation(cloth, col);
            double worst = 0;
            for (int s = 1; s <= kMasses; ++s) {
                const Index a = Index(2 * (s - 1) + col), b = Index(2 * s + col);
                const double stretch = double((cloth.x[b] - cloth.x[a]).norm()) - kRest;
                worst = std::max(worst, std::abs(stretch / ((kMasses - s + 1) * unit) - 1));
            }
            const double top =
                kStiffness * (double((cloth.x[2 + col] - cloth.x[col]).norm()) - kRest);
            qInfo("chain %d: elongation %.4f cm (expected %.4f cm, error %.3f %%), top spring "
                  "%.3f N, worst spring %.3f %% off",
                  col, 100 * measured, 100 * expected, 100 * std::abs(measured / expected - 1), top,
                  100 * worst);
            QVERIFY(std::abs(measured / expected - 1) < 0.01);
            QVERIFY(std::abs(top / (kMasses * kMass * kG) - 1) < 0.01);
            QVERIFY(worst < 0.01);
            QVERIFY(std::abs(cloth.x[2 * kMasses + col].x() - cloth.x[col].x()) < 1e-5f);
        }
        // At rest.
        for (const Vec3& v : cloth.v) QVERIFY(v.norm() < 1e-3f);
    }

    // The springs force's stiffness_scale scales the constraints' stiffness: twice as stiff,
    // half the stretch.
    void stiffnessScaleReachesTheConstraints() {
        Scene scene = chainScene("xpbd");
        scene.integrator->params().set("tethers", false);
        scene.integrator->params().set("damping_rate", 10.0);
        scene.forces[0]->params().set("stiffness_scale", 2.0);
        Simulation simulation(scene);
        runSeconds(simulation, 4.0);
        const double expected = kMass * kG / (2 * kStiffness) * kMasses * (kMasses + 1) / 2;
        const double measured = elongation(simulation.cloth(), 0);
        qInfo("stiffness_scale 2: elongation %.4f cm, expected %.4f cm", 100 * measured,
              100 * expected);
        QVERIFY(std::abs(measured / expected - 1) < 0.01);
        // Without the springs force there is no constraint: the chain falls apart.
        scene.forces[0]->setEnabled(false);
        scene.integrator->params().set("damping_rate", 0.0);
        Simulation loose(scene);
        runSeconds(loose, 0.5);
        // Free fall for 0.5 s: the bottom mass is about g t^2 / 2 = 1.23 m lower.
        QVERIFY(elongation(loose.cloth(), 0) > 1.0);
    }

    // Tethers hold every particle within its rest distance of the pins: the chain cannot
    // stretch, whatever its springs (the top particle of each chain is pinned).
    void tethersHoldTheChainAtItsRestLength() {
        Scene scene = chainScene("xpbd");
        scene.integrator->params().set("damping_rate", 10.0);
        Simulation simulation(scene);
        runSeconds(simulation, 2.0);
        const Cloth& cloth = simulation.cloth();
        for (int col = 0; col < 2; ++col) {
            const double measured = elongation(cloth, col);
            qInfo("tethers on: chain %d elongation %.2e m", col, measured);
            QVERIFY(std::abs(measured) < 1e-4);
            for (int s = 1; s <= kMasses; ++s) {
                const Real reach = (cloth.x[Index(2 * s + col)] - cloth.x[col]).norm();
                QVERIFY(reach <= Real(kRest * s) * (1 + 1e-5f));
            }
        }
    }

    // One particle under gravity: each substep of h gives v += h g, x += h v, so after n
    // substeps v = n h g and x = x0 + h^2 g n (n + 1) / 2. dt = 0.1 s with 4 substeps
    // (h = 0.025 s), 10 steps: n = 40, v = -9.81 m/s, y = -0.025^2 9.81 820 = -5.02763 m.
    void freeFallFollowsTheSubsteps() {
        Scene scene;
        GridSpec grid;
        grid.rows = grid.cols = 2;
        scene.cloth.grid = grid;
        scene.cloth.structural.enabled = scene.cloth.shear.enabled = scene.cloth.bend.enabled =
            false;
        scene.integrator = create<Integrator>("xpbd");
        scene.integrator->params().set("dt", 0.1);
        scene.integrator->params().set("substeps", std::int64_t(4));
        scene.forces.push_back(create<Force>("gravity"));
        scene.forces.back()->params().set("g", Vec3d(0, -9.81, 0));
        Simulation simulation(scene);
        const Vec3 start = simulation.cloth().x[3];
        for (int s = 0; s < 10; ++s) simulation.step();
        const Vec3 v = simulation.cloth().v[3];
        const Vec3 drop = simulation.cloth().x[3] - start;
        qInfo("after 1 s: v = %.5f m/s, drop = %.5f m", v.y(), drop.y());
        // Velocities follow from positions, (x - x_prev) / h, which float rounding at 5 m
        // limits to about 1e-5 m/s a substep; the continuous -g t^2 / 2 = -4.905 m is far off.
        QVERIFY(std::abs(v.y() + 9.81f) < 2e-3f);
        QVERIFY(std::abs(drop.y() + 5.02763f) < 1e-3f);
        QVERIFY(std::abs(drop.x()) < 1e-6f && std::abs(drop.z()) < 1e-6f);
    }

    // A pinned cloth: pins stay exactly where they are, at rest; `pins.move` carries them,
    // and the cloth follows.
    void pinsHoldAndMove() {
        Scene scene;
        GridSpec grid;
        grid.rows = grid.cols = 8;
        grid.width = grid.height = 1.0;
        scene.cloth.grid = grid;
        scene.integrator = create<Integrator>("xpbd");
        scene.forces.push_back(create<Force>("springs"));
        scene.forces.push_back(create<Force>("gravity"));
        auto pins = create<Constraint>("pins");
        pins->params().set("vertices", IntList{0, 7});
        scene.constraints.push_back(pins);
        Simulation simulation(scene);
        const Vec3 left = simulation.cloth().x[0], right = simulation.cloth().x[7];
        runSeconds(simulation, 1.0);
        QCOMPARE(simulation.cloth().x[0], left);
        QCOMPARE(simulation.cloth().x[7], right);
        QCOMPARE(simulation.cloth().v[0], Vec3(Vec3::Zero()));
        QVERIFY(simulation.cloth().x[63].y() < left.y() - 0.5f);  // the cloth hangs

        ActionContext context{simulation.cloth(), simulation.time()};
        pins->invoke("move", context,
                     {{"vertex", std::int64_t(-1)}, {"offset", Vec3d(0, 1, 0)}, {"duration", 0.5}});
        runSeconds(simulation, 1.5);
        const Vec3 moved = simulation.cloth().x[0] - left;
        QVERIFY((moved - Vec3(0, 1, 0)).norm() < 1e-5f);
        QVERIFY(simulation.cloth().x[63].y() < simulation.cloth().x[0].y() - 0.5f);
        QVERIFY(simulation.cloth().x[63].y() > left.y() - 1.5f);  // lifted with the pins
    }

    // Colliders run within the step: a cloth dropped on a contact plane stays on it.
    void collidersActWithinTheStep() {
        Scene scene;
        GridSpec grid;
        grid.rows = grid.cols = 12;
        grid.width = grid.height = 1.0;
        grid.origin = Vec3d(-0.5, 0.2, -0.5);
        grid.plane = GridSpec::Plane::XZ;
        scene.cloth.grid = grid;
        scene.integrator = create<Integrator>("xpbd");
        scene.forces.push_back(create<Force>("springs"));
        scene.forces.push_back(create<Force>("gravity"));
        auto plane = create<Collider>("plane");
        plane->params().set("point", Vec3d(0, 0, 0));
        plane->params().set("response", std::string("contact"));
        scene.colliders.push_back(plane);
        Simulation simulation(scene);
        runSeconds(simulation, 1.5);
        // Never nearer the plane than its thickness (5 mm by default) by more than 0.1 mm.
        for (const Vec3& p : simulation.cloth().x) QVERIFY(p.y() > 0.005f - 1e-4f);
        // It lies flat on the plane, at rest.
        const ClothStats stats = measure(simulation.cloth());
        QVERIFY(std::abs(stats.lowestY - 0.005) < 1e-3);
        QVERIFY(stats.kineticEnergy < 1e-4);
        QVERIFY(stats.maxStrain < 0.01);
    }

    // Springs removed between steps (as tearing removes them) stop acting at once: a
    // particle whose springs are all gone falls freely, and the rest hangs on.
    void tornSpringsLeaveTheConstraints() {
        Scene scene;
        GridSpec grid;
        grid.rows = grid.cols = 6;
        grid.width = grid.height = 1.0;
        scene.cloth.grid = grid;
        scene.integrator = create<Integrator>("xpbd");
        scene.forces.push_back(create<Force>("springs"));
        scene.forces.push_back(create<Force>("gravity"));
        auto pins = create<Constraint>("pins");
        pins->params().set("select", std::string("top_row"));
        scene.constraints.push_back(pins);
        Simulation simulation(scene);
        runSeconds(simulation, 0.5);
        Cloth& cloth = simulation.cloth();
        const Index corner = 35;  // bottom right
        for (std::size_t s = cloth.springs.size(); s-- > 0;)
            if (cloth.springs.i[s] == corner || cloth.springs.j[s] == corner) cloth.removeSpring(s);
        const Real y0 = cloth.x[corner].y();
        const Real vy0 = cloth.v[corner].y();
        runSeconds(simulation, 0.5);
        // Free fall from (y0, vy0): y = y0 + vy0 t - g t^2 / 2, up to the substeps' O(h).
        const double t = 0.5;
        const double expected = y0 + vy0 * t - 0.5 * 9.81 * t * t;
        qInfo("loose corner: y = %.4f m, free fall gives %.4f m", cloth.x[corner].y(), expected);
        QVERIFY(std::abs(cloth.x[corner].y() - expected) < 0.01);
        QVERIFY(measure(cloth).maxStrain < 0.01);
        QVERIFY(isFinite(cloth));
    }
};

QTEST_GUILESS_MAIN(TestXpbd)
#include "test_xpbd.moc"
