// The explicit_euler plugin: the forward Euler update by hand, the energy growth that theory
// predicts for an undamped spring, and pinned particles.

#include "StepRig.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>

#include <QtTest>
#include <cmath>
#include <memory>

using namespace weft;

namespace {

using Rig = test::StepRig;

}  // namespace

class TestExplicitEuler : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("explicit_euler").ends_with("weft_explicit_euler.so"));
        auto integrator = test::plugins().create("explicit_euler", ComponentKind::Integrator);
        const ParameterSet& params = integrator->params();
        for (const Parameter& p : params.all()) QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(params.getReal("viscosity"), 1.0);
        QCOMPARE(params.getReal("dt"), 0.00025);
        QCOMPARE(*params.find("dt")->spec.max, 0.1);
        QVERIFY_THROWS_EXCEPTION(ParameterError, integrator->params().set("viscosity", -0.1));
    }

    // By hand, dt = 0.1 s, viscosity 0.5, g = (0, -10, 0), v0 = (1, 0, 0), x0 = 0: the
    // position moves with the old velocity, x1 = (0.1, 0, 0), and
    // v1 = ((1, 0, 0) + 0.1 (0, -10, 0)) 0.5 = (0.5, -0.5, 0).
    void oneStepByHand() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), 2);
        rig.cloth.v[0] = Vec3(1, 0, 0);
        rig.addForce("gravity")->params().set("g", Vec3d(0, -10, 0));
        rig.useIntegrator("explicit_euler", 0.1);
        rig.integrator->params().set("viscosity", 0.5);
        rig.step();
        QVERIFY((rig.cloth.x[0] - Vec3(0.1f, 0, 0)).norm() < 1e-6f);
        QVERIFY((rig.cloth.v[0] - Vec3(0.5f, -0.5f, 0)).norm() < 1e-6f);
    }

    // Undamped spring, w = 10 rad/s, dt = 0.01 s. Forward Euler maps (w x, v) by
    // [[1, w dt], [-w dt, 1]], whose determinant is 1 + (w dt)^2: the energy
    // 1/2 m v^2 + 1/2 k x^2 grows by exactly 1.01 every step, 1.01^100 = 2.70481 after 100.
    void energyGrowsByOnePlusWdtSquaredPerStep() {
        const double k = 100, m = 1, dt = 0.01, w = 10;
        Rig rig;
        rig.cloth.addParticle(Vec3(-1, 0, 0), 1);
        rig.cloth.pin(0);
        rig.cloth.addParticle(Vec3(0.1f, 0, 0), Real(m));
        rig.cloth.springs.add(0, 1, 1.0f, Real(k), 0.0f, SpringKind::Structural);
        rig.addForce("springs");
        rig.useIntegrator("explicit_euler", dt);
        auto energy = [&] {
            const double x = rig.cloth.x[1].x(), v = rig.cloth.v[1].x();
            return 0.5 * m * v * v + 0.5 * k * x * x;
        };
        const double e0 = energy();
        const double factor = 1 + (w * dt) * (w * dt);
        double previous = e0, worst = 0;
        for (int n = 1; n <= 100; ++n) {
            rig.step();
            const double e = energy();
            worst = std::max(worst, std::abs(e / previous / factor - 1));
            previous = e;
        }
        qInfo("E100 / E0 = %.5f, theory 1.01^100 = %.5f; worst per-step factor error %.1e",
              previous / e0, std::pow(factor, 100), worst);
        QVERIFY(std::abs(previous / e0 / std::pow(factor, 100) - 1) < 1e-4);
        QVERIFY(worst < 1e-4);
    }

    void pinnedParticlesStayPut() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0.25f, 1.5f, -0.5f), 1);
        rig.cloth.addParticle(Vec3(1, 0, 0), 1);
        rig.cloth.springs.add(0, 1, 0.5f, 100.0f, 1.0f, SpringKind::Structural);
        rig.cloth.pin(0);
        rig.cloth.v[0] = Vec3(3, 0, 0);
        rig.addForce("springs");
        rig.addForce("gravity");
        rig.useIntegrator("explicit_euler", 0.0001);
        const Vec3 pinned = rig.cloth.x[0];
        const Vec3 free = rig.cloth.x[1];
        for (int n = 0; n < 2000; ++n) rig.step();
        QCOMPARE(rig.cloth.x[0], pinned);
        QCOMPARE(rig.cloth.v[0], Vec3(Vec3::Zero()));
        QVERIFY((rig.cloth.x[1] - free).norm() > 0.01f);
    }
};

QTEST_GUILESS_MAIN(TestExplicitEuler)
#include "test_explicit_euler.moc"
