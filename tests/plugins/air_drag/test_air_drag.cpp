// The air_drag plugin: f = -c v on every free particle, and the motion it gives a falling
// particle: the discrete approach to the terminal velocity m g / c.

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

class TestAirDrag : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("air_drag").ends_with("weft_air_drag.so"));
        auto drag = test::plugins().create("air_drag", ComponentKind::Force);
        const Parameter* c = drag->params().find("coefficient");
        QVERIFY(c);
        QCOMPARE(drag->params().getReal("coefficient"), 0.01);
        QCOMPARE(c->spec.unit, std::string("N·s/m"));
        QVERIFY(!c->spec.help.empty());
        QVERIFY_THROWS_EXCEPTION(ParameterError, drag->params().set("coefficient", -1.0));
    }

    // c = 0.5 N s/m, v = (2, -4, 1) m/s: f = (-1, 2, -0.5) N, whatever the mass; a pinned
    // particle moving (as a driven pin may) gets none.
    void forceIsMinusCoefficientTimesVelocity() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), 0.1f);
        rig.cloth.addParticle(Vec3(1, 0, 0), 7.0f);
        rig.cloth.addParticle(Vec3(2, 0, 0), 1.0f);
        rig.cloth.pin(2);
        for (Vec3& v : rig.cloth.v) v = Vec3(2, -4, 1);
        auto drag = rig.addForce("air_drag");
        drag->params().set("coefficient", 0.5);
        Force* list[] = {drag.get()};
        StepContext context;
        context.forces = list;
        context.computeForces(rig.cloth);
        QVERIFY((rig.cloth.force[0] - Vec3(-1, 2, -0.5f)).norm() < 1e-6f);
        QVERIFY((rig.cloth.force[1] - Vec3(-1, 2, -0.5f)).norm() < 1e-6f);
        QCOMPARE(rig.cloth.force[2], Vec3(Vec3::Zero()));
    }

    // m = 0.2 kg, c = 0.5 N s/m, g = 9.81 m/s^2, viscosity 1, dt = 1 ms. The update
    // v_{n+1} = v_n + dt (g - c v_n / m) has the fixed point m g / c = 3.924 m/s and reaches
    // v_t (1 - (1 - c dt / m)^n): at n = 400 (one time constant m / c = 0.4 s),
    // v_t (1 - 0.9975^400) = 0.63258 v_t, within O(dt) of the continuous 1 - e^-1 = 0.63212.
    void terminalVelocityIsMassTimesGravityOverCoefficient() {
        const double m = 0.2, c = 0.5, g = 9.81, dt = 0.001;
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), Real(m));
        rig.addForce("gravity");
        rig.addForce("air_drag")->params().set("coefficient", c);
        rig.useIntegrator("semi_implicit_euler", dt);
        rig.integrator->params().set("viscosity", 1.0);
        const double terminal = m * g / c;
        for (int n = 0; n < 400; ++n) rig.step();
        const double early = -rig.cloth.v[0].y() / terminal;
        QVERIFY(std::abs(early - (1 - std::pow(1 - c * dt / m, 400))) < 1e-4);
        QVERIFY(std::abs(early - (1 - std::exp(-1.0))) < 2 * c * dt / m);
        for (int n = 400; n < 10000; ++n) rig.step();  // 25 time constants
        const double measured = -rig.cloth.v[0].y();
        qInfo("v(0.4 s) / v_t = %.5f (discrete 0.63258); terminal %.5f m/s, m g / c = %.5f m/s",
              early, measured, terminal);
        QVERIFY(std::abs(measured / terminal - 1) < 1e-4);
        QVERIFY(std::abs(rig.cloth.v[0].x()) + std::abs(rig.cloth.v[0].z()) == 0);
    }

    // xpbd takes the drag's derivative df/dv = -c I implicitly: v_{n+1} = (v_n + h g) /
    // (1 + h c / m), which approaches m g / c from below, v_n = v_t (1 - (1 + h c / m)^-n),
    // however strong the drag. Here h c / m = 8.33: the explicit v_n + h (g - c v_n / m)
    // would multiply the distance to v_t by -7.33 at every step.
    void xpbdTakesAStrongDragImplicitly() {
        const double m = 0.01, c = 5, g = 9.81, h = 1.0 / 60;
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), Real(m));
        rig.addForce("gravity");
        rig.addForce("air_drag")->params().set("coefficient", c);
        rig.useIntegrator("xpbd", h);
        rig.integrator->params().set("damping_rate", 0.0);
        const double terminal = m * g / c, ratio = 1 + h * c / m;
        // xpbd's velocity is (x - x_start) / h in single precision: a few ulps of x over h.
        for (int n = 1; n <= 30; ++n) {
            rig.step();
            const double expected = terminal * (1 - std::pow(ratio, -n));
            QVERIFY2(std::abs(-rig.cloth.v[0].y() - expected) < 1e-4 * terminal,
                     qPrintable(QString("step %1: %2 m/s, expected %3")
                                    .arg(n)
                                    .arg(-rig.cloth.v[0].y())
                                    .arg(expected)));
        }
        QVERIFY(std::abs(-rig.cloth.v[0].y() / terminal - 1) < 1e-4);
    }
};

QTEST_GUILESS_MAIN(TestAirDrag)
#include "test_air_drag.moc"
