// The gravity plugin: it goes into cloth.acceleration (a = f / m + g, as the seed applies
// it), its potential energy, and free fall against the closed form of the discrete scheme,
// directly and through a Simulation.

#include "StepRig.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cmath>
#include <memory>

using namespace weft;

namespace {

using Rig = test::StepRig;

}  // namespace

class TestGravity : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("gravity").ends_with("weft_gravity.so"));
        auto gravity = test::plugins().create("gravity", ComponentKind::Force);
        const Parameter* g = gravity->params().find("g");
        QVERIFY(g);
        QCOMPARE(g->spec.type, ParamType::Vec3);
        QCOMPARE(g->spec.unit, std::string("m/s²"));
        QVERIFY(!g->spec.help.empty());
        QCOMPARE(gravity->params().getVec3("g"), Vec3d(0, -9.81, 0));
    }

    // The seed's a = f / m + g: g lands in the cloth's acceleration, forces stay zero.
    void goesIntoTheAcceleration() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), 0.1f);
        rig.cloth.addParticle(Vec3(1, 0, 0), 5.0f);
        auto gravity = rig.addForce("gravity");
        Force* list[] = {gravity.get()};
        StepContext context;
        context.forces = list;
        context.computeForces(rig.cloth);
        QCOMPARE(rig.cloth.acceleration, Vec3(0, -9.81f, 0));
        for (const Vec3& f : rig.cloth.force) QCOMPARE(f, Vec3(Vec3::Zero()));
    }

    // Free particles m = 2 kg at y = 3 m and m = 0.5 kg at y = -2 m, a pinned 1 kg at y = 5 m:
    // -sum m g . x = 2 (9.81) 3 + 0.5 (9.81) (-2) = 58.86 - 9.81 = 49.05 J.
    void potentialEnergyByHand() {
        Cloth cloth;
        cloth.addParticle(Vec3(0, 3, 0), 2);
        cloth.addParticle(Vec3(0, 5, 0), 1);
        cloth.addParticle(Vec3(1, -2, 4), 0.5f);
        cloth.pin(1);
        auto gravity = std::dynamic_pointer_cast<Force>(test::plugins().create("gravity"));
        QVERIFY(std::abs(*gravity->potentialEnergy(cloth) - 49.05) < 1e-4);
    }

    // Semi-implicit Euler from rest: v_n = g dt n, x_n = x0 + dt sum_{k<=n} v_k
    // = x0 + g dt^2 n (n + 1) / 2. At n = 100, dt = 0.01 s: -4.95405 m. The continuous
    // 1/2 g t^2 = 4.905 m differs by g dt t / 2 = 0.04905 m: first order in dt, so halving
    // dt halves the gap. Masses 0.1 kg and 5 kg fall alike.
    void freeFallMatchesTheDiscreteClosedForm() {
        const double g = 9.81;
        auto fall = [&](double dt, int steps, double* worst) {
            Rig rig;
            rig.cloth.addParticle(Vec3(0, 0, 0), 0.1f);
            rig.cloth.addParticle(Vec3(1, 0, 0), 5.0f);
            rig.addForce("gravity");
            rig.useIntegrator("semi_implicit_euler", dt);
            rig.integrator->params().set("viscosity", 1.0);
            for (int n = 1; n <= steps; ++n) {
                rig.step();
                const double expected = -g * dt * dt * n * (n + 1) / 2;
                if (worst)
                    *worst = std::max(*worst,
                                      std::abs(rig.cloth.x[0].y() - expected) / std::abs(expected));
                if (rig.cloth.x[0].y() != rig.cloth.x[1].y()) qFatal("the masses fall apart");
            }
            return double(rig.cloth.x[0].y());
        };
        double worst = 0;
        const double coarse = fall(0.01, 100, &worst);
        const double fine = fall(0.005, 200, nullptr);
        const double exact = -0.5 * g * 1.0 * 1.0;
        qInfo("y(1 s) = %.5f m (closed form -4.95405), worst relative error %.1e; gap to "
              "-gt^2/2: %.5f m (dt 0.01), %.5f m (dt 0.005)",
              coarse, worst, exact - coarse, exact - fine);
        QVERIFY(worst < 1e-5);
        QVERIFY(std::abs(coarse + 4.95405) < 1e-4);
        QVERIFY(std::abs(coarse - exact) <= g * 1.0 * 0.01);
        QVERIFY(std::abs((exact - coarse) / (exact - fine) - 2) < 0.01);
    }

    // The same fall through a Simulation built from a scene: a 2 x 2 grid without springs.
    void freeFallThroughASimulation() {
        Scene scene;
        GridSpec grid;
        grid.rows = 2;
        grid.cols = 2;
        grid.origin = Vec3d(0, 1, 0);
        scene.cloth.grid = grid;
        scene.cloth.structural.enabled = false;
        scene.cloth.shear.enabled = false;
        scene.cloth.bend.enabled = false;
        scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
        scene.cloth.mass.value = 0.1;
        scene.integrator = std::dynamic_pointer_cast<Integrator>(
            test::plugins().create("semi_implicit_euler", ComponentKind::Integrator));
        scene.integrator->params().set("dt", 0.01);
        scene.integrator->params().set("viscosity", 1.0);
        scene.forces.push_back(std::dynamic_pointer_cast<Force>(
            test::plugins().create("gravity", ComponentKind::Force)));
        Simulation simulation(scene);
        std::vector<Vec3> start = simulation.cloth().x;
        for (int n = 0; n < 100; ++n) simulation.step();
        for (std::size_t p = 0; p < start.size(); ++p)
            QVERIFY(std::abs(simulation.cloth().x[p].y() - (start[p].y() - 4.95405f)) < 1e-4f);
    }

    void pinnedParticleDoesNotFall() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 2, 0), 1);
        rig.cloth.addParticle(Vec3(1, 2, 0), 1);
        rig.cloth.pin(0);
        rig.addForce("gravity");
        rig.useIntegrator("semi_implicit_euler", 0.01);
        for (int n = 0; n < 100; ++n) rig.step();
        QCOMPARE(rig.cloth.x[0], Vec3(0, 2, 0));
        QVERIFY(rig.cloth.x[1].y() < 0);
    }
};

QTEST_GUILESS_MAIN(TestGravity)
#include "test_gravity.moc"
