// The non-finite guard: a step that produces NaN or infinity stops with a SimulationError
// naming the step (number and time), the component that ran last and one offending particle
// (index and value), before the value spreads; an exception thrown by a component inside a
// step becomes such an error too. `weft run` then exits 1 without writing a frame or a stats
// row that holds a non-finite number.
//
// The failures are planted at known steps and particles (tests/fakeplugins/
// FailingComponents.h and the components below), so the message is checked against those.

#include "BuiltinType.h"
#include "GridCloth.h"
#include "TestComponents.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Constraint.h>
#include <weft/Integrator.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

using namespace weft;

namespace {

// Moves nothing; at step `at_step` sets the y velocity of particle `particle` to NaN.
class NanVelocityIntegrator : public Integrator {
public:
    NanVelocityIntegrator() : Integrator(1e-3, 0.1) {
        params().integer("at_step", atStep_, 2);
        params().integer("particle", particle_, 3);
    }
    void step(const StepContext& context, Cloth& cloth) override {
        context.computeForces(cloth);
        if (context.step == atStep_)
            cloth.v[std::size_t(particle_)].y() = std::numeric_limits<Real>::quiet_NaN();
    }

private:
    int atStep_ = 2, particle_ = 3;
};

// Throws std::logic_error("bad pivot") from step() at step 1.
class ThrowingIntegrator : public Integrator {
public:
    ThrowingIntegrator() : Integrator(1e-3, 0.1) {}
    void step(const StepContext& context, Cloth&) override {
        if (context.step == 1) throw std::logic_error("bad pivot");
    }
};

// Throws an int, no std::exception, from postStep() at step 2.
class IntThrowingConstraint : public Constraint {
public:
    void postStep(const StepContext& context, Cloth&) override {
        if (context.step == 2) throw 42;
    }
};

// Throws std::runtime_error("lost its shape") from resolve() at step 1.
class ThrowingCollider : public Collider {
public:
    void resolve(const StepContext& context, Cloth&) override {
        if (context.step == 1) throw std::runtime_error("lost its shape");
    }
    Real signedDistance(const Vec3&) const override { return 1; }
};

// The standard plugins, the failing test plugin and the components above.
Registry& registry() {
    static const std::unique_ptr<Registry> instance = [] {
        auto r = test::standardRegistry();
        r->loadFile(std::string(WEFT_TEST_PLUGIN_DIR) + "/failing/weft_fake_failing.so");
        test::addTestComponents(*r);
        test::addBuiltinType<NanVelocityIntegrator>(*r, "nan_velocity_integrator",
                                                    "non-finite guard test");
        test::addBuiltinType<ThrowingIntegrator>(*r, "throwing_integrator",
                                                 "non-finite guard test");
        test::addBuiltinType<IntThrowingConstraint>(*r, "int_throwing_constraint",
                                                    "non-finite guard test");
        test::addBuiltinType<ThrowingCollider>(*r, "throwing_collider", "non-finite guard test");
        return r;
    }();
    return *instance;
}

bool allFinite(const std::vector<Vec3>& values) {
    for (const Vec3& value : values)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(value[c])) return false;
    return true;
}

// Steps until the first SimulationError (at most `limit` steps); its message, or empty.
QString stepUntilFailure(Simulation& simulation, int limit) {
    for (int s = 0; s < limit; ++s) {
        try {
            simulation.step();
        } catch (const SimulationError& e) {
            return QString::fromStdString(e.what());
        }
    }
    return {};
}

const char* kGrid4 = "cloth: {grid: {rows: 4, cols: 4}}\n";

}  // namespace

class TestNonfiniteGuard : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QVERIFY(registry().find("fake_nan_force")); }

    // The NaN appears in the force of one particle at step 4: the error names step 4 at
    // t = 4 dt = 0.004 s, the force by its name and type, and the particle, and comes before
    // the integrator moved anything, so positions and velocities are those after step 3.
    // Two threads on a 64 x 64 grid split the 4096 particles at 2048 (parts are multiples of
    // 1024, Parallel.h): particle 3000 is in the second part.
    void aNanForceIsCaughtBeforeItSpreads_data() {
        QTest::addColumn<int>("threads");
        QTest::addColumn<int>("size");
        QTest::addColumn<int>("particle");
        QTest::newRow("one thread, 4 x 4") << 1 << 4 << 5;
        QTest::newRow("two threads, 64 x 64, second part") << 2 << 64 << 3000;
    }
    void aNanForceIsCaughtBeforeItSpreads() {
        QFETCH(int, threads);
        QFETCH(int, size);
        QFETCH(int, particle);
        Scene scene = parseScene(QString("weft: 1\ncloth: {grid: {rows: %1, cols: %1}}\n"
                                         "integrator: {type: semi_implicit_euler, dt: 0.001}\n"
                                         "forces:\n  - {type: springs}\n  - {type: gravity}\n"
                                         "  - {type: fake_nan_force, name: leak, at_step: 4, "
                                         "particle: %2}\n")
                                     .arg(size)
                                     .arg(particle)
                                     .toStdString(),
                                 "leak.yaml", registry());
        Simulation simulation(scene);
        simulation.setThreads(threads);
        for (int s = 0; s < 4; ++s) simulation.step();
        const std::vector<Vec3> x = simulation.cloth().x, v = simulation.cloth().v;
        QVERIFY(allFinite(x) && allFinite(v));
        const QString message = stepUntilFailure(simulation, 1);
        QVERIFY2(message.startsWith("step 4 (t = 0.004 s): force leak (fake_nan_force) made the "
                                    "force on particle " +
                                    QString::number(particle) + " non-finite: (nan, "),
                 qPrintable(message));
        QCOMPARE(simulation.steps(), std::int64_t(4));
        QVERIFY(simulation.cloth().x == x);
        QVERIFY(simulation.cloth().v == v);
    }

    // Springs of 10^6 N/m on 0.625 g particles at dt = 0.01 s: explicit Euler is unstable
    // (dt sqrt(k/m) = 400 >> 2). The guard stops at the first step that is not finite: every
    // step before it left finite positions and velocities (checked here independently), and
    // the message gives that step's number and time (steps x dt), a component, and a particle
    // of the 16 with a non-finite value.
    void anExplodingSceneStopsAtItsFirstNonFiniteStep() {
        Scene scene = loadScene(test::dataPath("scenes/cli_explodes.yaml"), registry());
        Simulation simulation(scene);
        QString message;
        for (int s = 0; s < 5000 && message.isEmpty(); ++s) {
            QVERIFY(allFinite(simulation.cloth().x) && allFinite(simulation.cloth().v));
            message = stepUntilFailure(simulation, 1);
        }
        QVERIFY2(!message.isEmpty(), "no failure in 5000 steps");
        const auto head = QRegularExpression("^step (\\d+) \\(t = ([^ ]+) s\\): ").match(message);
        QVERIFY2(head.hasMatch(), qPrintable(message));
        QCOMPARE(head.captured(1).toLongLong(), qlonglong(simulation.steps()));
        QVERIFY2(std::abs(head.captured(2).toDouble() - 0.01 * double(simulation.steps())) < 1e-9,
                 qPrintable(message));
        const auto who =
            QRegularExpression("(force springs|integrator explicit_euler|constraint pins)")
                .match(message);
        QVERIFY2(who.hasMatch(), qPrintable(message));
        const auto particle =
            QRegularExpression("particle (\\d+)[ =a-z-]*[:=] \\(([^)]*)\\)").match(message);
        QVERIFY2(particle.hasMatch(), qPrintable(message));
        QVERIFY(particle.captured(1).toInt() < 16);
        QVERIFY2(particle.captured(2).contains("inf") || particle.captured(2).contains("nan"),
                 qPrintable(message));
        // A force caught it before the integrator spread it.
        if (who.captured(1).startsWith("force"))
            QVERIFY(allFinite(simulation.cloth().x) && allFinite(simulation.cloth().v));
    }

    // A non-finite velocity made by the integrator is found after the substep's constraints
    // and colliders ran: the error names the last of them and what the step ran.
    void theComponentThatRanLastIsNamed_data() {
        QTest::addColumn<QString>("components");
        QTest::addColumn<QString>("expected");
        QTest::newRow("integrator alone")
            << ""
            << "step 2 (t = 0.002 s): the cloth became non-finite after integrator "
               "nan_velocity_integrator (the last to run): velocity of particle 3 = (0, nan, 0)";
        QTest::newRow("then a constraint and a collider")
            << "constraints:\n  - {type: test_constraint}\ncolliders:\n  - {type: test_collider, "
               "strength: 100}\n"
            << "step 2 (t = 0.002 s): the cloth became non-finite after collider test_collider "
               "(the last to run; this step ran integrator nan_velocity_integrator, constraint "
               "test_constraint, collider test_collider): velocity of particle 3 = (0, nan, 0)";
    }
    void theComponentThatRanLastIsNamed() {
        QFETCH(QString, components);
        QFETCH(QString, expected);
        Scene scene = parseScene("weft: 1\n" + std::string(kGrid4) +
                                     "integrator: {type: nan_velocity_integrator}\n" +
                                     components.toStdString(),
                                 "last.yaml", registry());
        Simulation simulation(scene);
        QCOMPARE(stepUntilFailure(simulation, 10), expected);
        QCOMPARE(simulation.steps(), std::int64_t(2));
    }

    // An exception from any call into a component, std:: or not, and an event whose action
    // refuses: each stops the step with a SimulationError that says where, and the
    // simulation stays at the step that failed.
    void exceptionsInAStepBecomeSimulationErrors_data() {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<int>("step");
        QTest::addColumn<QString>("expected");
        const QString euler = "integrator: {type: semi_implicit_euler, dt: 0.001}\n";
        QTest::newRow("a force throws")
            << euler + "forces:\n  - {type: fake_throwing_force, at_step: 3}\n"
            << 3
            << "step 3 (t = 0.003 s): force fake_throwing_force threw in addForces: the fake "
               "widget jammed";
        QTest::newRow("an integrator throws")
            << "integrator: {type: throwing_integrator}\n"
            << 1 << "step 1 (t = 0.001 s): integrator throwing_integrator threw in step: bad pivot";
        QTest::newRow("a collider throws")
            << euler + "colliders:\n  - {type: throwing_collider, name: wall}\n"
            << 1
            << "step 1 (t = 0.001 s): collider wall (throwing_collider) threw in resolve: lost "
               "its shape";
        QTest::newRow("a constraint throws an int")
            << euler + "constraints:\n  - {type: int_throwing_constraint}\n"
            << 2
            << "step 2 (t = 0.002 s): constraint int_throwing_constraint threw in postStep: an "
               "exception that is not a std::exception";
        QTest::newRow("an event's action refuses")
            << euler + "constraints:\n  - {type: pins, vertices: [0]}\n"
                       "events:\n  - {at: 0.002, do: pins.pin, args: {vertex: 99}}\n"
            << 2
            << "step 2 (t = 0.002 s): the event at 0.002 s (pins.pin) failed: pins.pin: vertex 99";
    }
    void exceptionsInAStepBecomeSimulationErrors() {
        QFETCH(QString, scene);
        QFETCH(int, step);
        QFETCH(QString, expected);
        Scene parsed = parseScene("weft: 1\n" + std::string(kGrid4) + scene.toStdString(),
                                  "throws.yaml", registry());
        Simulation simulation(parsed);
        for (int s = 0; s < step; ++s) simulation.step();
        const QString message = stepUntilFailure(simulation, 1);
        QVERIFY2(message.startsWith(expected), qPrintable(message));
        QCOMPARE(simulation.steps(), std::int64_t(step));
        // Stepping again meets the same failure, never a crash.
        QVERIFY(stepUntilFailure(simulation, 1).startsWith(expected));
    }

    // The check the step makes (weft::isFiniteRange, by bits) against std::isfinite, for the floats
    // at the edges of the exponent's range and every NaN class, in any of the three
    // components of a position or a velocity, at the start, inside and at the end of a cloth
    // of 39 particles (not a multiple of any vector width).
    void theFinitenessCheckTellsEveryKindOfFloat() {
        const std::uint32_t patterns[] = {0x00000000u, 0x80000000u, 0x00000001u, 0x007fffffu,
                                          0x00800000u, 0x3f800000u, 0x7f7fffffu, 0xff7fffffu,
                                          0x7f800000u, 0xff800000u, 0x7f800001u, 0x7fc00000u,
                                          0x7fffffffu, 0xffffffffu, 0xffc00000u, 0x7f000000u,
                                          0x7effffffu};
        GridSpec grid;
        grid.rows = 3;
        grid.cols = 13;
        Cloth cloth = test::gridCloth(grid);
        QVERIFY(isFiniteRange(cloth, 0, cloth.particleCount()));
        for (const std::uint32_t bits : patterns) {
            const Real value = std::bit_cast<Real>(bits);
            for (const std::size_t p : {std::size_t(0), std::size_t(17), std::size_t(38)})
                for (int c = 0; c < 3; ++c)
                    for (const bool velocity : {false, true}) {
                        Vec3& slot = velocity ? cloth.v[p] : cloth.x[p];
                        const Real kept = slot[c];
                        slot[c] = value;
                        QVERIFY2(isFiniteRange(cloth, 0, cloth.particleCount()) ==
                                     bool(std::isfinite(value)),
                                 qPrintable(QString::number(bits, 16)));
                        slot[c] = kept;
                    }
        }
    }

    // `weft run` of the corpus scene whose force leaks NaN into particle 5 at step 4, with a
    // frame and a stats row after every step: the initial frame and the frames after steps
    // 0 to 3 are written, 5 in all, then the run exits 1. Every number in them is finite.
    void runWritesNoNonFiniteFrameOrStatsRow() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir("plugins"));
        QVERIFY(QFile::copy(QStringLiteral(WEFT_TEST_PLUGIN_DIR) + "/failing/weft_fake_failing.so",
                            dir.filePath("plugins/weft_fake_failing.so")));
        const QString frames = dir.filePath("frames"), stats = dir.filePath("stats.csv");
        const auto r =
            test::runCli({"run",
                          QString::fromStdString(test::dataPath("bad/plugin_nan_force.yaml")),
                          "--plugin-dir", dir.filePath("plugins"), "--steps", "100", "--export",
                          frames, "--every", "1", "--stats", stats, "--quiet"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(
            r.err.contains("simulation failed: step 4 (t = 0.004 s): force fake_nan_force made "
                           "the force on particle 5 non-finite"),
            qPrintable(r.err));
        const QStringList written = QDir(frames).entryList(QDir::Files, QDir::Name);
        QCOMPARE(written, (QStringList{"frame_00000.obj", "frame_00001.obj", "frame_00002.obj",
                                       "frame_00003.obj", "frame_00004.obj"}));
        auto numbersFinite = [](const QString& text, QString* bad) {
            static const QRegularExpression separators("[\\s,/]+");
            for (const QString& token : text.split(separators, Qt::SkipEmptyParts)) {
                if (token.startsWith('#')) continue;
                bool number = false;
                const double value = token.toDouble(&number);
                const QString lower = token.toLower();
                if ((number && !std::isfinite(value)) || lower.contains("nan") ||
                    lower.contains("inf")) {
                    *bad = token;
                    return false;
                }
            }
            return true;
        };
        for (const QString& name : written) {
            QFile file(frames + "/" + name);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QStringList lines = QString::fromUtf8(file.readAll()).split('\n');
            lines.removeFirst();  // the comment: "weft frame K, t = ..."
            QString bad;
            QVERIFY2(numbersFinite(lines.join('\n'), &bad), qPrintable(name + ": " + bad));
        }
        QFile csv(stats);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList rows = QString::fromUtf8(csv.readAll()).trimmed().split('\n');
        QCOMPARE(rows.size(), 1 + 5);
        for (int k = 1; k < rows.size(); ++k) {
            QCOMPARE(rows[k].split(',')[1].toInt(), k - 1);  // the step count of the row
            QString bad;
            QVERIFY2(numbersFinite(rows[k], &bad), qPrintable(rows[k]));
        }
    }
};

QTEST_GUILESS_MAIN(TestNonfiniteGuard)
#include "test_nonfinite_guard.moc"
