// Forces that take the PartwiseForce role, and StepContext::integrateParticles, which runs
// them with an explicit integrator's update as one parallel job: the same bits as the
// separate loops (the clearing, each force's own loop, the check, the update, the check of
// the state) for any number of threads; a non-finite force or a throwing one stops the step
// before anything moved, as it does through computeForces; a non-finite update is reported by
// the Simulation's own check, which the job leaves out only when it found the state finite.

#include "BuiltinType.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/PartwiseForce.h>
#include <weft/Registry.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/StepContext.h>

#include <QtTest>
#include <limits>
#include <stdexcept>

using namespace weft;

namespace {

// Pulls every particle towards where it was built, -k (x - restX); at step `at_step` it makes
// particle `particle`'s force NaN (fault 1) or throws from that particle's part (fault 2).
class AnchorForce : public Force, public PartwiseForce {
public:
    AnchorForce() {
        params().real("k", k_, 3.0);
        params().integer("fault", fault_, 0);
        params().integer("at_step", atStep_, -1);
        params().integer("particle", particle_, 0);
    }
    void addForces(const StepContext& context, Cloth& cloth) override {
        prepareParts(context, cloth, 1);
        addPartForces(context, cloth, 0, 0, cloth.particleCount());
    }
    void prepareParts(const StepContext&, Cloth&, int) override {}
    void addPartForces(const StepContext& context, Cloth& cloth, int, std::size_t begin,
                       std::size_t end) override {
        const Real k = static_cast<Real>(k_);
        for (std::size_t p = begin; p < end; ++p)
            cloth.force[p] -= k * (cloth.x[p] - cloth.restX[p]);
        const auto faulty = std::size_t(particle_);
        if (context.step != atStep_ || faulty < begin || faulty >= end) return;
        if (fault_ == 1) cloth.force[faulty].x() = std::numeric_limits<Real>::quiet_NaN();
        if (fault_ == 2) throw std::runtime_error("the anchor slipped");
    }

private:
    double k_ = 3;
    int fault_ = 0, atStep_ = -1, particle_ = 0;
};

// A force without the role, adding nothing: a scene with it takes the separate loops.
class SilentForce : public Force {
public:
    void addForces(const StepContext&, Cloth&) override {}
};

// The seed's semi-implicit update through integrateParticles; at step `at_step` it sets the
// y velocity of particle `particle` to NaN in its update.
class NanUpdateIntegrator : public Integrator {
public:
    NanUpdateIntegrator() : Integrator(1e-3, 0.1) {
        params().integer("at_step", atStep_, -1);
        params().integer("particle", particle_, 0);
    }
    void step(const StepContext& context, Cloth& cloth) override {
        context.integrateParticles(cloth, [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                if (cloth.invMass[p] == 0) continue;
                cloth.v[p] += context.dt * (cloth.invMass[p] * cloth.force[p] + cloth.acceleration);
                cloth.x[p] += context.dt * cloth.v[p];
                if (context.step == atStep_ && p == std::size_t(particle_))
                    cloth.v[p].y() = std::numeric_limits<Real>::quiet_NaN();
            }
        });
    }

private:
    int atStep_ = -1, particle_ = 0;
};

Registry& registry() {
    static const std::unique_ptr<Registry> instance = [] {
        auto r = test::standardRegistry();
        test::addBuiltinType<AnchorForce>(*r, "anchor_force", "partwise forces test");
        test::addBuiltinType<SilentForce>(*r, "silent_force", "partwise forces test");
        test::addBuiltinType<NanUpdateIntegrator>(*r, "nan_update_integrator",
                                                  "partwise forces test");
        return r;
    }();
    return *instance;
}

// A 64 x 64 drape (4096 particles: two parts on two threads, four on four) with springs,
// gravity and the anchor, pinned at two corners, and `extra` appended to its forces.
Scene drape(const std::string& integrator, const std::string& extra = {}) {
    return parseScene("weft: 1\ncloth:\n  grid: {rows: 64, cols: 64, width: 2, height: 2, "
                      "plane: xz}\n  springs:\n    structural: {stiffness: 1000, damping: 0.05}\n"
                      "    shear: {stiffness: 500, damping: 0.05}\n"
                      "    bend: {stiffness: 50, damping: 0.01}\n"
                      "integrator: " +
                          integrator +
                          "\nforces:\n  - {type: springs}\n"
                          "  - {type: gravity}\n  - {type: anchor_force, k: 0.5}\n" +
                          extra + "constraints:\n  - {type: pins, vertices: [0, 63]}\n",
                      "drape.yaml", registry());
}

// The positions and velocities after `steps` steps.
std::pair<std::vector<Vec3>, std::vector<Vec3>> run(Scene scene, int threads, int steps) {
    Simulation simulation(scene);
    simulation.setThreads(threads);
    for (int s = 0; s < steps; ++s) simulation.step();
    return {simulation.cloth().x, simulation.cloth().v};
}

// One substep of `scene`'s integrator driven through a StepContext, as the Simulation does;
// what the trace says of the state.
bool stateCheckedInOneSubstep(Scene& scene, int threads) {
    Simulation simulation(scene);
    std::vector<Force*> forces;
    for (const auto& f : simulation.scene().forces) forces.push_back(f.get());
    StepContext context;
    context.dt = static_cast<Real>(simulation.timeStep());
    context.threads = threads;
    context.forces = forces;
    StepContext::Trace trace;
    context.trace = &trace;
    simulation.scene().integrator->step(context, simulation.cloth());
    return trace.stateChecked;
}

const std::string kSemiImplicit = "{type: semi_implicit_euler, dt: 0.0001, damping_rate: 0.5}";

}  // namespace

class TestPartwiseForces : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // The job checks the state itself only when every force takes the role; with one that
    // does not, the forces, the update and the check are separate loops again.
    void theJobRunsOnlyWhenEveryForceIsPartwise() {
        Scene partwise = drape(kSemiImplicit);
        Scene mixed = drape(kSemiImplicit, "  - {type: silent_force}\n");
        for (int threads : {1, 2}) {
            QVERIFY(stateCheckedInOneSubstep(partwise, threads));
            QVERIFY(!stateCheckedInOneSubstep(mixed, threads));
        }
    }

    // 300 steps of the drape: one job a step (every force partwise) and the separate loops
    // (the silent force added) give the same bits, on 1 to 4 threads, for both explicit
    // integrators; and the cloth did move.
    void theJobGivesTheBitsOfSeparateLoops_data() {
        QTest::addColumn<QString>("integrator");
        QTest::newRow("semi-implicit Euler") << QString::fromStdString(kSemiImplicit);
        QTest::newRow("explicit Euler")
            << "{type: explicit_euler, dt: 0.00002, viscosity: 0.99999}";
    }
    void theJobGivesTheBitsOfSeparateLoops() {
        QFETCH(QString, integrator);
        const std::string type = integrator.toStdString();
        const auto reference = run(drape(type, "  - {type: silent_force}\n"), 1, 300);
        const auto start = run(drape(type), 1, 0);
        QVERIFY((reference.first[4095] - start.first[4095]).norm() > 1e-4f);
        for (int threads : {1, 2, 3, 4}) {
            QVERIFY2(run(drape(type), threads, 300) == reference,
                     qPrintable(QString::number(threads)));
            QVERIFY2(run(drape(type, "  - {type: silent_force}\n"), threads, 300) == reference,
                     qPrintable(QString::number(threads)));
        }
    }

    // A partwise force that makes a NaN at step 5, in the second of two parts, or throws
    // there: the step stops with the message computeForces gives, naming the force, before
    // the update moved anything.
    void aFaultyPartwiseForceStopsTheStepBeforeAnythingMoved_data() {
        QTest::addColumn<int>("fault");
        QTest::addColumn<QString>("expected");
        QTest::newRow("NaN") << 1
                             << "step 5 (t = 0.0005 s): force anchor (anchor_force) made the "
                                "force on particle 3000 non-finite: (nan, ";
        QTest::newRow("throws") << 2
                                << "step 5 (t = 0.0005 s): force anchor (anchor_force) threw in "
                                   "addForces: the anchor slipped";
    }
    void aFaultyPartwiseForceStopsTheStepBeforeAnythingMoved() {
        QFETCH(int, fault);
        QFETCH(QString, expected);
        for (int threads : {1, 2}) {
            Scene scene =
                drape(kSemiImplicit, "  - {type: anchor_force, name: anchor, fault: " +
                                         std::to_string(fault) + ", at_step: 5, particle: 3000}\n");
            Simulation simulation(scene);
            simulation.setThreads(threads);
            for (int s = 0; s < 5; ++s) simulation.step();
            const std::vector<Vec3> x = simulation.cloth().x, v = simulation.cloth().v;
            QString message;
            try {
                simulation.step();
            } catch (const SimulationError& e) {
                message = QString::fromStdString(e.what());
            }
            QVERIFY2(message.startsWith(expected), qPrintable(message));
            QCOMPARE(simulation.steps(), std::int64_t(5));
            QVERIFY(simulation.cloth().x == x);
            QVERIFY(simulation.cloth().v == v);
        }
    }

    // An update that writes a NaN: the job's own check finds it, and the Simulation's check
    // names the integrator and the particle, on one thread and on two.
    void aNonFiniteUpdateIsReportedByTheStep() {
        for (int threads : {1, 2}) {
            Scene scene = drape("{type: nan_update_integrator, at_step: 3, particle: 2500}");
            Simulation simulation(scene);
            simulation.setThreads(threads);
            QString message;
            try {
                for (int s = 0; s < 10; ++s) simulation.step();
            } catch (const SimulationError& e) {
                message = QString::fromStdString(e.what());
            }
            QVERIFY2(message.startsWith("step 3 (t = 0.003 s): the cloth became non-finite after "
                                        "integrator nan_update_integrator (the last to run"),
                     qPrintable(message));
            QVERIFY2(message.contains("velocity of particle 2500 = (") && message.contains("nan"),
                     qPrintable(message));
        }
    }
};

QTEST_GUILESS_MAIN(TestPartwiseForces)
#include "test_partwise_forces.moc"
