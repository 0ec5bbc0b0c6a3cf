// The implicit_euler plugin: one step of (M - h df/dv - h^2 df/dx) dv = h (f + h df/dx v)
// against the same solve by hand, a hanging chain at its statics, stiff springs that an
// explicit step cannot carry kept stable at dt = 1/60 s with the energy never above where it
// started (backward Euler only dissipates), free fall, and pins; the spring graph
// preconditioner against block Jacobi; BDF2 against the undamped oscillator's analytic
// motion and the known amplitude decay of both methods, with their orders of convergence.

#include "CreateComponent.h"
#include "IntegratorStages.h"
#include "StepRig.h"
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
#include <complex>
#include <memory>
#include <numbers>

using namespace weft;
using test::create;

namespace {

void runSeconds(Simulation& simulation, double seconds) {
    const long steps = std::lround(seconds / simulation.timeStep());
    for (long s = 0; s < steps; ++s) simulation.step();
}

// Kinetic plus potential energy (springs, gravity) of a simulation's cloth, J.
double totalEnergy(const Simulation& simulation) {
    double energy = measure(simulation.cloth()).kineticEnergy;
    for (const auto& force : simulation.scene().forces)
        if (auto potential = force->potentialEnergy(simulation.cloth())) energy += *potential;
    return energy;
}

// A 16 x 16 cloth, 1 kg, lying flat and held at two corners of one edge (a small drape-N),
// with springs a hundred times the seed's: k = 1e5 N/m structural. Per particle m = 1/256 kg; the
// stiffest mode, w ~ 2 sqrt(4 k / m) ~ 4e4 rad/s, needs dt < 2 / w = 5e-5 s explicitly: dt = 1/60 s
// is 300 times that.
Scene stiffCurtain(const std::string& integrator) {
    Scene scene;
    GridSpec grid;
    grid.rows = grid.cols = 16;
    grid.width = grid.height = 1.0;
    grid.plane = GridSpec::Plane::XZ;
    scene.cloth.grid = grid;
    scene.cloth.structural.stiffness = 1e5;
    scene.cloth.structural.damping = 1;
    scene.cloth.shear.stiffness = 1e4;
    scene.cloth.shear.damping = 1;
    scene.cloth.bend.stiffness = 100;
    scene.cloth.bend.damping = 0.1;
    scene.integrator = create<Integrator>(integrator);
    scene.integrator->params().set("dt", 1.0 / 60.0);
    scene.forces.push_back(create<Force>("springs"));
    scene.forces.push_back(create<Force>("gravity"));
    auto pins = create<Constraint>("pins");
    pins->params().set("select", std::string("top_corners"));
    scene.constraints.push_back(pins);
    return scene;
}

// An undamped spring-mass oscillator along x: particle 1 (m = 1 kg) on a spring of
// k = 4 pi^2 N/m, L0 = 1 m, to pinned particle 0 at the origin, released at rest from
// x = 1.1 m: x(t) = 1 + 0.1 cos(2 pi t), a period of 1 s. The force is linear in x along the
// spring, so each linearised step is the method's exact step.
struct Oscillator {
    static constexpr double omega = 2 * std::numbers::pi;
    test::StepRig rig;

    Oscillator(const std::string& method, double h) {
        rig.cloth.addParticle(Vec3(0, 0, 0), 1);
        rig.cloth.addParticle(Vec3(1.1f, 0, 0), 1);
        rig.cloth.pin(0);
        rig.cloth.springs.add(0, 1, 1.0f, Real(omega * omega), 0.0f, SpringKind::Structural);
        rig.addForce("springs");
        rig.useIntegrator("implicit_euler", h);
        rig.integrator->params().set("method", method);
        rig.integrator->params().set("tolerance", 1e-12);
    }
    double displacement() const { return double(rig.cloth.x[1].x()) - 1.0; }
    // Spring plus kinetic energy, J.
    double energy() const {
        const double u = displacement(), v = double(rig.cloth.v[1].x());
        return 0.5 * omega * omega * u * u + 0.5 * v * v;
    }
};

// |x(T) - x_exact(T)| after one period with step h.
double periodError(const std::string& method, double h) {
    Oscillator oscillator(method, h);
    const long steps = std::lround(1.0 / h);
    for (long s = 0; s < steps; ++s) oscillator.rig.step();
    return std::abs(oscillator.displacement() - 0.1);
}

// The slope of ln E over the steps [from, to) of a run of `to` steps: the energy's decay rate
// per step, least squares (the energy of a BDF2 orbit wobbles a little within a period).
double energyDecayPerStep(Oscillator& oscillator, int from, int to) {
    double sn = 0, se = 0, snn = 0, sne = 0;
    int count = 0;
    for (int s = 0; s < to; ++s) {
        oscillator.rig.step();
        if (s + 1 < from) continue;
        const double n = s + 1, e = std::log(oscillator.energy());
        sn += n;
        se += e;
        snn += n * n;
        sne += n * e;
        ++count;
    }
    return (count * sne - sn * se) / (count * snn - sn * sn);
}

}  // namespace

class TestImplicitEuler : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        // The third-party plugin of the role tests (tests/fakeplugins/fake_third_party.cpp).
        test::plugins().loadDirectories({std::string(WEFT_TEST_PLUGIN_DIR) + "/third_party"});
        QVERIFY(test::plugins().find("tendons"));
    }
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("implicit_euler").ends_with("weft_implicit_euler.so"));
        auto integrator = create<Integrator>("implicit_euler");
        const ParameterSet& params = integrator->params();
        for (const Parameter& p : params.all()) QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(params.getReal("dt"), 1.0 / 60.0);
        QCOMPARE(params.getInt("substeps"), std::int64_t(1));
        QVERIFY(params.getReal("tolerance") > 0 && params.getReal("tolerance") < 1e-2);
        QCOMPARE(params.getString("method"), std::string("backward_euler"));
        QVERIFY(params.getInt("max_iterations") >= 50);
        // It leaves the constraints and colliders to the Simulation.
        const StepContext::Trace stages = test::stagesRunBy(*integrator);
        QVERIFY(!stages.projected && !stages.resolved);
        QVERIFY_THROWS_EXCEPTION(ParameterError, integrator->params().set("tolerance", 0.0));
    }

    // Particle 1 (m = 2 kg) at (1.1, 0, 0) with v = (0.2, 0.3, 0), joined to pinned particle 0
    // at the origin by k = 100 N/m, c = 3 N s/m, L0 = 1 m; h = 0.1 s, no gravity. Along the
    // spring (x): f = -(k 0.1 + c 0.2) = -10.6 N, df/dx = -k, df/dv = -c, so
    //     (2 + 0.1 * 3 + 0.01 * 100) dv = 0.1 (-10.6 - 0.1 * 100 * 0.2): dv = -1.26 / 3.3.
    // Across it (y): df/dx = -k (1 - L0 / l) = -100 / 11, no damping, so
    //     (2 + 0.01 * 100 / 11) dv = 0.1 * 0.1 * (-100 / 11) * 0.3: dv = -0.0272727 / 2.0909091.
    // Then v = (0.2 - 0.3818182, 0.3 - 0.0130435) and x = (1.1, 0) + 0.1 v.
    void oneStepByHand() {
        test::StepRig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), 1);
        rig.cloth.addParticle(Vec3(1.1f, 0, 0), 2);
        rig.cloth.pin(0);
        rig.cloth.v[1] = Vec3(0.2f, 0.3f, 0);
        rig.cloth.springs.add(0, 1, 1.0f, 100.0f, 3.0f, SpringKind::Structural);
        rig.addForce("springs");
        rig.useIntegrator("implicit_euler", 0.1);
        rig.integrator->params().set("tolerance", 1e-10);
        rig.step();
        const Vec3 v(0.2f - 1.26f / 3.3f, 0.3f - 0.0272727f / 2.0909091f, 0);
        const Vec3 x = Vec3(1.1f, 0, 0) + 0.1f * v;
        qInfo("v = (%.7f, %.7f, %.7f), expected (%.7f, %.7f, 0)", rig.cloth.v[1].x(),
              rig.cloth.v[1].y(), rig.cloth.v[1].z(), v.x(), v.y());
        QVERIFY((rig.cloth.v[1] - v).norm() < 1e-5f);
        QVERIFY((rig.cloth.x[1] - x).norm() < 1e-5f);
        QCOMPARE(rig.cloth.x[0], Vec3(Vec3::Zero()));
        QCOMPARE(rig.cloth.v[0], Vec3(Vec3::Zero()));
    }

    // The seed issue's chain, 10 masses of 0.1 kg under a pin with k = 1000 N/m: dv = 0 needs
    // f = 0, so the step's fixed point is the statics, (m g / k) N (N + 1) / 2 = 5.3955 cm,
    // which the method's own damping reaches (its slowest mode, 14.9 rad/s, loses 3 % of its
    // amplitude per step of 1/60 s: 6 s leave 2e-5 of it).
    void hangingChainSettlesAtItsStaticStretch() {
        constexpr int n = 10;
        constexpr double m = 0.1, k = 1000, rest = 0.1, g = 9.81;
        test::StepRig rig;
        for (int p = 0; p <= n; ++p) rig.cloth.addParticle(Vec3(0, Real(-rest * p), 0), Real(m));
        for (int s = 0; s < n; ++s)
            rig.cloth.springs.add(s, s + 1, Real(rest), Real(k), 0, SpringKind::Structural);
        rig.cloth.pin(0);
        rig.addForce("springs");
        rig.addForce("gravity");
        rig.useIntegrator("implicit_euler", 1.0 / 60.0);
        rig.integrator->params().set("tolerance", 1e-10);
        rig.integrator->params().set("max_iterations", std::int64_t(1000));
        for (int step = 0; step < 360; ++step) rig.step();
        const double expected = (m * g / k) * n * (n + 1) / 2;
        const double measured = double(rig.cloth.x[0].y() - rig.cloth.x[n].y()) - n * rest;
        double worst = 0;
        for (int s = 1; s <= n; ++s) {
            const double stretch = double((rig.cloth.x[s] - rig.cloth.x[s - 1]).norm()) - rest;
            worst = std::max(worst, std::abs(stretch / ((n - s + 1) * m * g / k) - 1));
        }
        qInfo("elongation %.4f cm (expected %.4f cm, error %.3f %%), worst spring %.3f %% off",
              100 * measured, 100 * expected, 100 * std::abs(measured / expected - 1), 100 * worst);
        QVERIFY(std::abs(measured / expected - 1) < 0.01);
        QVERIFY(worst < 0.01);
        for (const Vec3& v : rig.cloth.v) QVERIFY(v.norm() < 1e-3f);
    }

    // Stiff springs at dt = 1/60 s: backward Euler dissipates, so the total energy never
    // rises above its start (up to the solver's tolerance), nothing blows up and the cloth
    // keeps its shape. Semi-implicit Euler at the same step blows up.
    void stiffSpringsStayStableAtSixtyHertz() {
        Scene scene = stiffCurtain("implicit_euler");
        Simulation simulation(scene);
        const double start = totalEnergy(simulation);
        double highest = start;
        for (int step = 0; step < 300; ++step) {  // 5 s
            simulation.step();
            highest = std::max(highest, totalEnergy(simulation));
        }
        const ClothStats stats = measure(simulation.cloth());
        qInfo("energy start %.4f J, highest %.4f J, end %.4f J; max strain %.4f", start, highest,
              totalEnergy(simulation), stats.maxStrain);
        QVERIFY(highest <= start + 1e-3 * std::abs(start) + 1e-6);
        // It swung down and lost energy doing so (hanging, its centre is 0.5 m lower: 4.9 J).
        QVERIFY(totalEnergy(simulation) < start - 1.0);
        QVERIFY(stats.maxStrain < 0.05);
        QVERIFY(isFinite(simulation.cloth()));

        Scene explicitScene = stiffCurtain("semi_implicit_euler");
        Simulation explicitRun(explicitScene);
        QVERIFY_THROWS_EXCEPTION(SimulationError, runSeconds(explicitRun, 5.0));
    }

    // A spring source without derivatives of its own (the third-party `tendons`, which takes
    // the SpringSource role) gets the report's spring derivatives with its scales: the stiff
    // curtain stays stable at 60 Hz and follows the run with the standard springs (to the
    // solver's tolerance: the two sum their forces in other orders). Taken as a constant
    // force instead, it would blow up as semi-implicit Euler does above.
    void springSourcesWithoutDerivativesAreTreatedImplicitly() {
        Scene standard = stiffCurtain("implicit_euler");
        Scene thirdParty = stiffCurtain("implicit_euler");
        QCOMPARE(thirdParty.forces[0]->type(), std::string("springs"));
        thirdParty.forces[0] = create<Force>("tendons");
        Simulation expected(standard), seen(thirdParty);
        runSeconds(expected, 2.0);
        runSeconds(seen, 2.0);
        QVERIFY(isFinite(seen.cloth()));
        double largest = 0;
        for (std::size_t p = 0; p < seen.cloth().particleCount(); ++p)
            largest = std::max(largest, double((seen.cloth().x[p] - expected.cloth().x[p]).norm()));
        QVERIFY2(largest < 2e-3, QByteArray::number(largest));
        QVERIFY(measure(seen.cloth()).maxStrain < 0.05);
    }

    // No forces with derivatives: dv = h a exactly, the same scheme as semi-implicit Euler.
    // v_n = n h g, y_n = h^2 g n (n + 1) / 2: h = 0.1 s, n = 10: v = -9.81 m/s,
    // y = -0.01 * 9.81 * 55 = -5.3955 m.
    void freeFall() {
        test::StepRig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), 0.5f);
        rig.addForce("gravity")->params().set("g", Vec3d(0, -9.81, 0));
        rig.useIntegrator("implicit_euler", 0.1);
        for (int step = 0; step < 10; ++step) rig.step();
        QVERIFY(std::abs(rig.cloth.v[0].y() + 9.81f) < 1e-4f);
        QVERIFY(std::abs(rig.cloth.x[0].y() + 5.3955f) < 1e-4f);
    }

    // The two preconditioners solve the same system: a step of the stiff curtain swinging down
    // (after 20 converged steps), solved to 1e-8 with either, leaves the springs with the same
    // lengths. A preconditioner that were not the inverse of a symmetric positive definite
    // matrix (a wrong ordering or factor) would stall the conjugate gradient short of that.
    void springGraphSolvesTheSameSystem() {
        auto run = [](const std::string& preconditioner, double tolerance, std::int64_t cap) {
            Scene scene = stiffCurtain("implicit_euler");
            ParameterSet& params = scene.integrator->params();
            params.set("tolerance", 1e-8);
            params.set("max_iterations", std::int64_t(100000));
            Simulation simulation(scene);
            for (int step = 0; step < 20; ++step) simulation.step();
            params.set("preconditioner", preconditioner);
            params.set("tolerance", tolerance);
            params.set("max_iterations", cap);
            simulation.step();
            // Each structural spring's strain.
            const Cloth& cloth = simulation.cloth();
            std::vector<double> strain;
            for (std::size_t e = 0; e < cloth.springs.size(); ++e)
                if (cloth.springs.kind[e] == SpringKind::Structural)
                    strain.push_back(
                        double((cloth.x[cloth.springs.j[e]] - cloth.x[cloth.springs.i[e]]).norm()) /
                            double(cloth.springs.restLength[e]) -
                        1);
            return strain;
        };
        QCOMPARE(stiffCurtain("implicit_euler").integrator->params().getString("preconditioner"),
                 std::string("spring_graph"));
        const std::vector<double> converged = run("spring_graph", 1e-8, 100000);
        const std::vector<double> jacobiConverged = run("block_jacobi", 1e-8, 100000);
        auto distance = [](const std::vector<double>& a, const std::vector<double>& b) {
            double largest = 0;
            for (std::size_t e = 0; e < a.size(); ++e)
                largest = std::max(largest, std::abs(a[e] - b[e]));
            return largest;
        };
        const double same = distance(converged, jacobiConverged);
        qInfo("structural strains of the two converged steps within %.2e", same);
        QVERIFY(same < 1e-5);
    }

    // Backward Euler's step on the undamped oscillator is the scaled rotation
    // (x, v / w) -> (x + h v1, v1 / w) with factor 1 / sqrt(1 + (w h)^2): the energy falls by
    // exactly 1 + (w h)^2 per step. BDF2's falls by |z|^2, z the principal root of
    // (3/2 - i w h) z^2 - 2 z + 1/2 = 0 (its other root, near 1/3, dies out within a few
    // steps), and its period is 2 pi / arg z steps.
    void oscillatorLosesTheKnownEnergyPerStep() {
        const double h = 1.0 / 40.0, wh = Oscillator::omega * h;
        Oscillator euler("backward_euler", h);
        const double eulerRate = energyDecayPerStep(euler, 1, 80);
        const double eulerExpected = -std::log(1 + wh * wh);
        Oscillator bdf2("bdf2", h);
        const double bdf2Rate = energyDecayPerStep(bdf2, 40, 400);
        const std::complex<double> a(1.5, -wh), disc = std::sqrt(4.0 - 2.0 * a);
        const std::complex<double> z1 = (2.0 + disc) / (2.0 * a), z2 = (2.0 - disc) / (2.0 * a);
        const std::complex<double> z = std::abs(z1) > std::abs(z2) ? z1 : z2;
        const double bdf2Expected = 2 * std::log(std::abs(z));
        qInfo("energy decay per step: Euler %.5e (expected %.5e), BDF2 %.5e (expected %.5e)",
              eulerRate, eulerExpected, bdf2Rate, bdf2Expected);
        QVERIFY(std::abs(eulerRate / eulerExpected - 1) < 0.01);
        QVERIFY(std::abs(bdf2Rate / bdf2Expected - 1) < 0.1);
        // The swing kept over 40 steps (one period): BDF2 keeps far more of it.
        QVERIFY(std::exp(40 * bdf2Rate) > 0.97 && std::exp(40 * eulerRate) < 0.4);

        // The period of BDF2's orbit, from its upward zero crossings, against 2 pi / arg z
        // steps and against the exact 1 s it approaches as h falls.
        Oscillator timing("bdf2", h);
        std::vector<double> crossings;
        double before = timing.displacement();
        for (int s = 1; s <= 400; ++s) {
            timing.rig.step();
            const double now = timing.displacement();
            if (s > 40 && before < 0 && now >= 0) crossings.push_back(s - now / (now - before));
            before = now;
        }
        QVERIFY(crossings.size() >= 5);
        const double period = h * (crossings.back() - crossings.front()) / (crossings.size() - 1);
        const double expectedPeriod = h * 2 * std::numbers::pi / std::arg(z);
        qInfo("BDF2 period %.5f s (root %.5f s, exact 1 s)", period, expectedPeriod);
        QVERIFY(std::abs(period - expectedPeriod) < 1e-3);
        QVERIFY(std::abs(period - 1) < 0.03);
    }

    // The error after one period falls as h for backward Euler and as h^2 for BDF2: halving
    // the step halves the one and quarters the other.
    void convergenceOrdersAreOneAndTwo() {
        const double steps[] = {1.0 / 100, 1.0 / 200, 1.0 / 400};
        for (const char* method : {"backward_euler", "bdf2"}) {
            double errors[3];
            for (int k = 0; k < 3; ++k) errors[k] = periodError(method, steps[k]);
            const double order1 = std::log2(errors[0] / errors[1]);
            const double order2 = std::log2(errors[1] / errors[2]);
            qInfo("%s: errors %.3e %.3e %.3e, observed orders %.2f %.2f", method, errors[0],
                  errors[1], errors[2], order1, order2);
            const double expected = std::string(method) == "bdf2" ? 2.0 : 1.0;
            QVERIFY(std::abs(order1 - expected) < 0.2);
            QVERIFY(std::abs(order2 - expected) < 0.2);
        }
    }

    // Pinned particles of the stiff cloth stay exactly where they are, at rest.
    void pinnedParticlesStayPut() {
        Scene scene = stiffCurtain("implicit_euler");
        Simulation simulation(scene);
        const Vec3 left = simulation.cloth().x[0], right = simulation.cloth().x[15];
        runSeconds(simulation, 1.0);
        QCOMPARE(simulation.cloth().x[0], left);
        QCOMPARE(simulation.cloth().x[15], right);
        QCOMPARE(simulation.cloth().v[0], Vec3(Vec3::Zero()));
        QVERIFY(simulation.cloth().x[255].y() < left.y() - 0.3f);
    }
};

QTEST_GUILESS_MAIN(TestImplicitEuler)
#include "test_implicit_euler.moc"
