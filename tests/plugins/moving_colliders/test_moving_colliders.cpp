// Moving colliders and continuous contact (SurfaceCollider.h), on the plane and the sphere:
// a particle or a solid that crosses the other within one step is caught on the side it came
// from; friction drags a particle along with a sliding plane (Coulomb: the relative speed falls
// at mu g) and turns a cloth with a turning ball; a solid moving into a particle pushes it.

#include "ParticleScene.h"
#include "TestSupport.h"

#include <weft/Registry.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cmath>
#include <numbers>
#include <string>

using namespace weft;
using test::particleScene;

namespace {

constexpr double kG = 9.81;

}  // namespace

class TestMovingColliders : public QObject {
    Q_OBJECT

private slots:
    // 20 m/s towards a ball of 5 cm radius, one step of 1/60 s: the particle would end
    // 13 cm past the ball; it is caught on the near side, thickness away from the surface,
    // with its approaching velocity removed.
    void aFastParticleDoesNotPassThroughASmallBall() {
        Scene scene = particleScene("[-0.2, 0, 0]", 1.0 / 60,
                                    "  - {type: sphere, center: [0, 0, 0], radius: 0.05}\n", false);
        Simulation simulation(scene);
        simulation.cloth().v[0] = Vec3(20, 0, 0);
        simulation.step();
        const Vec3 x = simulation.cloth().x[0];
        qInfo("ends at x = %.6f m", double(x.x()));
        QVERIFY(std::abs(x.x() - Real(-0.055)) < 1e-5f);
        QVERIFY(std::abs(simulation.cloth().v[0].x()) < 1e-4f);
    }

    // The ball moves at 20 m/s through a particle at rest: one step takes the ball's centre
    // from 0.2 m before the particle to 0.13 m past it; the particle is pushed ahead of it.
    void aFastBallSweepsAParticleAhead() {
        Scene scene = particleScene(
            "[0, 0, 0]", 1.0 / 60,
            "  - {type: sphere, center: [-0.2, 0, 0], radius: 0.05, velocity: [20, 0, 0]}\n",
            false);
        Simulation simulation(scene);
        simulation.step();
        const double ballX = -0.2 + 20.0 / 60;
        const Vec3 x = simulation.cloth().x[0];
        qInfo("ball at %.4f m, particle at %.4f m, moving at %.3f m/s", ballX, double(x.x()),
              double(simulation.cloth().v[0].x()));
        QVERIFY(std::abs(double(x.x()) - (ballX + 0.055)) < 1e-4);
        QVERIFY(std::abs(double(simulation.cloth().v[0].x()) - 20) < 1e-3);
    }

    // A plane sliding at 1 m/s under a particle resting on it: kinetic friction accelerates
    // the particle at mu g = 4.905 m/s^2 until it moves with the plane, at t = 0.204 s.
    void aSlidingPlaneDragsAParticleWithCoulombFriction() {
        Scene scene = particleScene("[0, 0.005, 0]", 1e-3,
                                    "  - {type: plane, point: [0, 0, 0], mu: 0.5, "
                                    "velocity: [1, 0, 0]}\n",
                                    true);
        Simulation simulation(scene);
        for (int s = 0; s < 100; ++s) simulation.step();
        const double speed = double(simulation.cloth().v[0].x());
        qInfo("after 0.1 s: %.4f m/s (Coulomb: %.4f)", speed, 0.5 * kG * 0.1);
        QVERIFY(std::abs(speed - 0.5 * kG * 0.1) < 0.02 * 0.5 * kG * 0.1);
        for (int s = 0; s < 400; ++s) simulation.step();
        QVERIFY(std::abs(simulation.cloth().v[0].x() - 1) < 1e-3f);
        QVERIFY(std::abs(simulation.cloth().x[0].y() - Real(0.005)) < 1e-5f);
    }

    // A plane rising at 1 m/s lifts the particle on it, thickness above it; under `stop` (the
    // report's rule) the particle it stops takes the plane's velocity.
    void aRisingPlaneLiftsTheParticle_data() {
        QTest::addColumn<QString>("response");
        QTest::newRow("contact") << "contact";
        QTest::newRow("stop") << "stop";
    }
    void aRisingPlaneLiftsTheParticle() {
        QFETCH(QString, response);
        Scene scene = particleScene("[0, 0.005, 0]", 1e-3,
                                    "  - {type: plane, point: [0, 0, 0], velocity: [0, 1, 0], "
                                    "response: " +
                                        response.toStdString() + "}\n",
                                    true);
        Simulation simulation(scene);
        for (int s = 0; s < 1000; ++s) simulation.step();
        const Vec3 x = simulation.cloth().x[0];
        const Real v = simulation.cloth().v[0].y();
        qInfo("%s: particle at y = %.5f m, %.5f m/s", qPrintable(response), double(x.y()),
              double(v));
        if (response == "contact") {
            QVERIFY(std::abs(x.y() - Real(1.005)) < 1e-5f);
            QVERIFY(std::abs(v - 1) < 1e-3f);
            return;
        }
        // The report's rule never moves a particle: one on or below the plane takes its
        // velocity, then gravity lets it fall behind by g dt^2 per step, 9.81 mm in 1000.
        QVERIFY(std::abs(v - 1) < 1e-5f);
        QVERIFY(std::abs(x.y() - Real(1 - 1000 * kG * 1e-6)) < 1e-4f);
    }

    // A 0.4 m patch resting on top of a ball of radius 0.5 that turns at 180 degrees per
    // second about the vertical through its centre, friction 0.4: the patch comes to turn with
    // the ball. Its angular velocity about the axis is measured as a rigid body's would be,
    // angular momentum over moment of inertia.
    void aClothOnATurningBallTurnsWithIt() {
        Scene scene = parseScene(
            "weft: 1\n"
            "cloth:\n"
            "  grid: {rows: 9, cols: 9, width: 0.4, height: 0.4, plane: xz, origin: [-0.2, "
            "0.52, -0.2]}\n"
            "  mass: 0.1\n"
            "  springs:\n"
            "    structural: {stiffness: 10000, damping: 0.05}\n"
            "    shear: {stiffness: 500, damping: 0.05}\n"
            "    bend: {stiffness: 10, damping: 0.01}\n"
            "integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0}\n"
            "forces: [{type: springs}, {type: gravity}]\n"
            "colliders:\n"
            "  - {type: sphere, center: [0, 0, 0], radius: 0.5, mu: 0.4, pivot: [0, 0, 0], "
            "angular_velocity: [0, 3.14159265358979, 0]}\n",
            "turning.yaml", test::plugins());
        Simulation simulation(scene);
        simulation.advance(2.0);
        const Cloth& cloth = simulation.cloth();
        double momentum = 0, inertia = 0;
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
            const Vec3d r(cloth.x[p].x(), 0, cloth.x[p].z());
            momentum += cloth.mass[p] * r.cross(cloth.v[p].cast<double>()).y();
            inertia += cloth.mass[p] * r.squaredNorm();
        }
        const double omega = momentum / inertia;
        qInfo("the patch turns at %.4f rad/s (the ball at %.4f)", omega, std::numbers::pi);
        QVERIFY(std::abs(omega - std::numbers::pi) < 0.05 * std::numbers::pi);
        for (const Vec3& x : cloth.x) QVERIFY(x.norm() > 0.5f - 1e-3f);
    }
};

QTEST_GUILESS_MAIN(TestMovingColliders)
#include "test_moving_colliders.moc"
