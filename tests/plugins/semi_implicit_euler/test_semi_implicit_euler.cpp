// The semi_implicit_euler plugin against the theory of the discrete scheme: the undamped
// oscillator's period and its conserved quantity, the seed's viscosity and its terminal
// velocity, the dt-independent damping rate, and pinned particles.

#include "StepRig.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>

#include <QtTest>
#include <cmath>
#include <memory>
#include <numbers>

using namespace weft;

namespace {

using Rig = test::StepRig;

// m = 1 kg on a spring of k = 100 N/m (w = 10 rad/s) to a pinned anchor one rest length
// away, released from rest at displacement 0.1 m. The particle's x is the displacement.
Rig oscillator(const std::string& integrator, double dt) {
    Rig rig;
    rig.cloth.addParticle(Vec3(-1, 0, 0), 1);
    rig.cloth.pin(0);
    rig.cloth.addParticle(Vec3(0.1f, 0, 0), 1);
    rig.cloth.springs.add(0, 1, 1.0f, 100.0f, 0.0f, SpringKind::Structural);
    rig.addForce("springs");
    rig.useIntegrator(integrator, dt);
    if (integrator == "semi_implicit_euler") rig.integrator->params().set("viscosity", 1.0);
    return rig;
}

}  // namespace

class TestSemiImplicitEuler : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins()
                    .originOf("semi_implicit_euler")
                    .ends_with("weft_semi_implicit_euler.so"));
        auto integrator = test::plugins().create("semi_implicit_euler", ComponentKind::Integrator);
        const ParameterSet& params = integrator->params();
        for (const Parameter& p : params.all()) QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(params.getReal("viscosity"), 0.9998);
        QCOMPARE(params.getReal("damping_rate"), 0.0);
        QCOMPARE(params.find("damping_rate")->spec.unit, std::string("1/s"));
        QVERIFY(params.contains("dt"));
        QVERIFY(params.contains("substeps"));
        QVERIFY_THROWS_EXCEPTION(ParameterError, integrator->params().set("viscosity", 1.5));
        QVERIFY_THROWS_EXCEPTION(ParameterError, integrator->params().set("damping_rate", -1.0));
    }

    // By hand, dt = 0.1 s, viscosity 0.5, g = (0, -10, 0), v0 = (1, 0, 0), x0 = 0:
    // v1 = ((1, 0, 0) + 0.1 (0, -10, 0)) 0.5 = (0.5, -0.5, 0); x1 = 0.1 v1 = (0.05, -0.05, 0).
    void oneStepByHand() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), 2);
        rig.cloth.v[0] = Vec3(1, 0, 0);
        rig.addForce("gravity")->params().set("g", Vec3d(0, -10, 0));
        rig.useIntegrator("semi_implicit_euler", 0.1);
        rig.integrator->params().set("viscosity", 0.5);
        rig.step();
        QVERIFY((rig.cloth.v[0] - Vec3(0.5f, -0.5f, 0)).norm() < 1e-6f);
        QVERIFY((rig.cloth.x[0] - Vec3(0.05f, -0.05f, 0)).norm() < 1e-6f);
    }

    // x_{n+1} - 2 x_n + x_{n-1} = -(w dt)^2 x_n: a sampled sinusoid with cos(w' dt) =
    // 1 - (w dt)^2 / 2. w dt = 0.1: w' = 10.00417 rad/s, T' = 2 pi / w' = 0.628057 s, against
    // the continuous 0.628319 s (0.042 % apart; the 1e-4 tolerance tells them apart).
    void oscillatorHasTheDiscretePeriod() {
        const double dt = 0.01, w = 10;
        const double expected = 2 * std::numbers::pi * dt / std::acos(1 - (w * dt) * (w * dt) / 2);
        QVERIFY(std::abs(expected - 0.62806) < 1e-5);
        Rig rig = oscillator("semi_implicit_euler", dt);
        std::vector<double> crossings;
        double previous = rig.cloth.x[1].x();
        for (int n = 1; n <= 64000; ++n) {  // about 100 periods
            rig.step();
            const double current = rig.cloth.x[1].x();
            // Linear interpolation: near a zero the sinusoid is straight to O(dt^3).
            if ((previous > 0) != (current > 0))
                crossings.push_back(dt * (n - 1 + previous / (previous - current)));
            previous = current;
        }
        QVERIFY(crossings.size() > 150);
        const double period =
            2 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
        const double error = std::abs(period / expected - 1);
        qInfo("period %.6f s over %zu half-periods, expected %.6f s, relative error %.2e", period,
              crossings.size() - 1, expected, error);
        QVERIFY(error < 1e-4);
    }

    // Symplectic Euler conserves Q = v^2 + w^2 x^2 - dt w^2 x v exactly (post-step x, v):
    // expand Q_{n+1} with v' = v - dt w^2 x, x' = x + dt v'. The energy E = (Q + dt w^2 x v)/2
    // therefore oscillates in a band and cannot drift: with E0 = Q/2 (released at rest),
    // E/E0 - 1 lies in [-(w dt/2)/(1 + w dt/2), (w dt/2)/(1 - w dt/2)] = [-0.0476, 0.0526].
    void energyStaysInABandWithoutDrift() {
        const double dt = 0.01, w = 10, k = 100, m = 1;
        Rig rig = oscillator("semi_implicit_euler", dt);
        auto energy = [&] {
            const double x = rig.cloth.x[1].x(), v = rig.cloth.v[1].x();
            return 0.5 * m * v * v + 0.5 * k * x * x;
        };
        auto invariant = [&] {
            const double x = rig.cloth.x[1].x(), v = rig.cloth.v[1].x();
            return v * v + w * w * x * x - dt * w * w * x * v;
        };
        const double e0 = energy(), q0 = invariant();
        const double half = w * dt / 2;
        double low = 0, high = 0, drift = 0;
        for (int n = 0; n < 100000; ++n) {
            rig.step();
            const double r = energy() / e0 - 1;
            low = std::min(low, r);
            high = std::max(high, r);
            drift = std::max(drift, std::abs(invariant() / q0 - 1));
        }
        qInfo("E/E0 - 1 in [%.5f, %.5f] over 1e5 steps; max |Q/Q0 - 1| = %.2e", low, high, drift);
        QVERIFY(low >= -half / (1 + half) - 1e-4);
        QVERIFY(high <= half / (1 - half) + 1e-4);
        // The band is really explored: the particle does oscillate.
        QVERIFY(high > 0.05 && low < -0.045);
        QVERIFY(drift < 1e-3);
    }

    // v_{n+1} = (v_n + g dt) nu has the fixed point g dt nu / (1 - nu): nu = 0.99, dt = 0.01 s,
    // g = 9.81 m/s^2 gives 9.7119 m/s, and half the step halves it (the seed's factor damps
    // per step, not per second).
    void viscosityGivesTheSeedsTerminalVelocity() {
        for (double dt : {0.01, 0.005}) {
            Rig rig;
            rig.cloth.addParticle(Vec3(0, 0, 0), 0.5f);
            rig.addForce("gravity");
            rig.useIntegrator("semi_implicit_euler", dt);
            rig.integrator->params().set("viscosity", 0.99);
            for (int n = 0; n < 4000; ++n) rig.step();  // 0.99^4000 ~ 4e-18
            const double expected = 9.81 * dt * 0.99 / (1 - 0.99);
            const double measured = -rig.cloth.v[0].y();
            qInfo("dt %.3f s: terminal velocity %.5f m/s, expected %.5f m/s", dt, measured,
                  expected);
            QVERIFY(std::abs(measured / expected - 1) < 1e-4);
        }
    }

    // A free particle coasting at 1 m/s: with damping_rate r = 2 1/s its speed after 1 s is
    // e^-2 = 0.13534 whatever the step; the seed's viscosity 0.98 gives 0.98^100 = 0.1326 at
    // dt = 0.01 s but 0.98^200 = 0.0176 at dt = 0.005 s.
    void dampingRateDoesNotDependOnTheStep() {
        auto speedAfterOneSecond = [](double dt, bool rate) {
            Rig rig;
            rig.cloth.addParticle(Vec3(0, 0, 0), 1);
            rig.cloth.v[0] = Vec3(1, 0, 0);
            rig.useIntegrator("semi_implicit_euler", dt);
            if (rate)
                rig.integrator->params().set("damping_rate", 2.0);
            else
                rig.integrator->params().set("viscosity", 0.98);
            const int steps = int(std::lround(1.0 / dt));
            for (int n = 0; n < steps; ++n) rig.step();
            return double(rig.cloth.v[0].x());
        };
        const double coarse = speedAfterOneSecond(0.01, true);
        const double fine = speedAfterOneSecond(0.005, true);
        qInfo("damping_rate 2: v(1 s) = %.6f (dt 0.01), %.6f (dt 0.005), e^-2 = %.6f", coarse, fine,
              std::exp(-2.0));
        QVERIFY(std::abs(fine / coarse - 1) < 0.01);
        QVERIFY(std::abs(coarse / std::exp(-2.0) - 1) < 1e-4);
        const double seedCoarse = speedAfterOneSecond(0.01, false);
        const double seedFine = speedAfterOneSecond(0.005, false);
        qInfo("viscosity 0.98: v(1 s) = %.6f (dt 0.01), %.6f (dt 0.005)", seedCoarse, seedFine);
        QVERIFY(std::abs(seedCoarse / std::pow(0.98, 100) - 1) < 1e-4);
        QVERIFY(std::abs(seedFine / std::pow(0.98, 200) - 1) < 1e-4);
        QVERIFY(seedFine < 0.5 * seedCoarse);
    }

    // A pinned particle pulled by a stretched spring, under gravity, even given a velocity,
    // stays exactly where it is with v = 0, while its free partner moves.
    void pinnedParticlesStayPut() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0.25f, 1.5f, -0.5f), 1);
        rig.cloth.addParticle(Vec3(1, 0, 0), 1);
        rig.cloth.springs.add(0, 1, 0.5f, 100.0f, 1.0f, SpringKind::Structural);
        rig.cloth.pin(0);
        rig.cloth.v[0] = Vec3(3, 0, 0);
        rig.addForce("springs");
        rig.addForce("gravity");
        rig.useIntegrator("semi_implicit_euler", 0.001);
        const Vec3 pinned = rig.cloth.x[0];
        const Vec3 free = rig.cloth.x[1];
        for (int n = 0; n < 1000; ++n) rig.step();
        QCOMPARE(rig.cloth.x[0], pinned);
        QCOMPARE(rig.cloth.v[0], Vec3(Vec3::Zero()));
        QVERIFY((rig.cloth.x[1] - free).norm() > 0.1f);
    }
};

QTEST_GUILESS_MAIN(TestSemiImplicitEuler)
#include "test_semi_implicit_euler.moc"
