// weft bench as a user runs it: one `bench key=value ...` line per case, parsed here with a
// regular expression and checked against what the case must be (drape-8 has 64 particles and
// 306 springs, the step count follows from the preset's dt), identical strains for 1 and 2
// threads, a table, and clear errors for bad input and unusable presets. Scene files named
// with --scenes run the same way, for their own duration, and report the pairs of triangles
// that intersect at the end (a mesh of two crossing triangles has one). swing-N, the drape
// with no damping, reports the energy kept: all of it for semi-implicit Euler at its small
// step (a symplectic method), much less for backward Euler at 1/60 s.

#include "TestSupport.h"

#include <weft/SceneIO.h>

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <map>

using weft::test::runCli;

namespace {

struct Line {
    QString scene, integrator, simS, maxStrain, meanStrain;
    int threads = 0;
    long long particles = 0, springs = 0, steps = 0, pairs = -1;
    double wall = 0, msPerStep = 0, particleStepsPerSecond = 0, max = 0, mean = 0, wallPerSimS = 0;
};

const QRegularExpression kLine(
    R"(^bench scene=([A-Za-z0-9_.-]+) integrator=([a-z0-9_]+) threads=(\d+) particles=(\d+) springs=(\d+) )"
    R"(steps=(\d+) sim_s=(\S+) wall_s=(\d+\.\d{3}) ms_per_step=(\S+) particle_steps_per_s=(\d\.\d+e-?\d+) )"
    R"(max_strain=(\S+) mean_abs_strain=(\S+) wall_per_sim_s=(\S+) intersecting_pairs=(\d+)$)");

QList<Line> benchLines(const QString& out) {
    QList<Line> lines;
    for (const QString& text : out.split('\n')) {
        if (!text.startsWith("bench ")) continue;
        const auto m = kLine.match(text);
        if (!m.hasMatch()) {
            qWarning("not in the bench format: %s", qPrintable(text));
            lines.append(Line{});
            continue;
        }
        Line l;
        l.scene = m.captured(1);
        l.integrator = m.captured(2);
        l.threads = m.captured(3).toInt();
        l.particles = m.captured(4).toLongLong();
        l.springs = m.captured(5).toLongLong();
        l.steps = m.captured(6).toLongLong();
        l.simS = m.captured(7);
        l.wall = m.captured(8).toDouble();
        l.msPerStep = m.captured(9).toDouble();
        l.particleStepsPerSecond = m.captured(10).toDouble();
        l.maxStrain = m.captured(11);
        l.meanStrain = m.captured(12);
        l.max = l.maxStrain.toDouble();
        l.mean = l.meanStrain.toDouble();
        l.wallPerSimS = m.captured(13).toDouble();
        l.pairs = m.captured(14).toLongLong();
        lines.append(l);
    }
    return lines;
}

// Integrator type -> dt of the presets in the source tree whose integrator is loaded.
std::map<std::string, double> loadablePresets() {
    std::map<std::string, double> presets;
    const QDir dir(QString::fromStdString(weft::test::scenePath("bench")));
    for (const QString& name : dir.entryList({"drape_*.yaml"}, QDir::Files)) {
        const std::string type = name.mid(6, name.size() - 6 - 5).toStdString();
        const weft::ComponentInfo* info = weft::test::plugins().find(type);
        if (!info || info->kind != weft::ComponentKind::Integrator) continue;
        const weft::Scene scene =
            weft::loadScene(dir.filePath(name).toStdString(), weft::test::plugins());
        presets[type] = scene.integrator->timeStep();
    }
    return presets;
}

QString sourcePreset(const char* name) {
    return QString::fromStdString(weft::test::scenePath(std::string("bench/") + name));
}

}  // namespace

class TestBench : public QObject {
    Q_OBJECT
private slots:
    void printsOneLinePerCase() {
        const auto presets = loadablePresets();
        QVERIFY(presets.count("semi_implicit_euler"));
        QVERIFY(presets.count("explicit_euler"));
        const auto r = runCli({"bench", "--sizes", "8", "--seconds", "0.01", "--repeat", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<Line> lines = benchLines(r.out);
        // Every loadable preset, on 1 and on 2 threads.
        QCOMPARE(lines.size(), int(2 * presets.size()));
        std::map<std::string, std::map<int, Line>> byCase;
        for (const Line& l : lines) {
            QVERIFY(!l.scene.isEmpty());
            QCOMPARE(l.scene, QString("drape-8"));
            QVERIFY(l.threads == 1 || l.threads == 2);
            // 8 x 8 vertices; structural 2 * 8 * 7 = 112, shear 2 * 7 * 7 = 98, bend 2 * 8 * 6
            // = 96.
            QCOMPARE(l.particles, 64LL);
            QCOMPARE(l.springs, 306LL);
            const double dt = presets.at(l.integrator.toStdString());
            QCOMPARE(l.steps, (long long)std::ceil(0.01 / dt - 1e-9));
            QVERIFY(std::abs(l.simS.toDouble() - double(l.steps) * dt) <= 1e-6);
            QVERIFY(l.wall > 0 || l.msPerStep > 0);
            // Both rates come from the same wall time: their product is the particle count,
            // to the three significant figures each is printed with.
            QVERIFY2(std::abs(l.particleStepsPerSecond * l.msPerStep / 1000.0 / 64.0 - 1.0) < 0.01,
                     qPrintable(QString("%1 * %2").arg(l.particleStepsPerSecond).arg(l.msPerStep)));
            // A drape that hangs, not one that blew apart, nor one that went through itself.
            QVERIFY(l.mean >= 0 && l.mean <= l.max && l.max < 0.5);
            QCOMPARE(l.pairs, 0LL);
            byCase[l.integrator.toStdString()][l.threads] = l;
        }
        QCOMPARE(byCase.size(), presets.size());
        for (auto& [integrator, threads] : byCase) {
            QCOMPARE(int(threads.size()), 2);
            // Bit-identical runs print identical strains.
            QCOMPARE(threads[1].maxStrain, threads[2].maxStrain);
            QCOMPARE(threads[1].meanStrain, threads[2].meanStrain);
        }
        QVERIFY(r.out.contains(QRegularExpression(R"(\nscene +integrator +threads +particles)")));
    }

    void swingReportsTheEnergyKept() {
        const auto r = runCli({"bench", "--sizes", "8", "--cases", "swing", "--integrators",
                               "semi_implicit_euler,implicit_euler", "--threads", "1", "--seconds",
                               "0.5", "--repeat", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QRegularExpression swing(
            R"(^bench scene=swing-8 integrator=([a-z_]+) threads=1 .* intersecting_pairs=\d+ )"
            R"(energy_kept=(\S+)$)",
            QRegularExpression::MultilineOption);
        std::map<std::string, double> kept;
        for (auto it = swing.globalMatch(r.out); it.hasNext();) {
            const auto m = it.next();
            kept[m.captured(1).toStdString()] = m.captured(2).toDouble();
        }
        QVERIFY2(kept.size() == 2, qPrintable(r.out));
        QVERIFY(!r.out.contains("scene=drape-8"));
        qInfo("energy kept: semi-implicit Euler %.4f, backward Euler %.4f",
              kept["semi_implicit_euler"], kept["implicit_euler"]);
        QVERIFY(std::abs(kept["semi_implicit_euler"] - 1) < 0.02);
        QVERIFY(kept["implicit_euler"] > 0 && kept["implicit_euler"] < 0.9);
        QVERIFY(r.out.contains(QRegularExpression(R"(\n *scene +integrator .*energy kept\n)")));
    }

    void rejectsBadInput() {
        auto check = [](const QStringList& args, const QString& message) {
            const auto r = runCli(QStringList{"bench"} + args);
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains(message), qPrintable(r.err));
            QVERIFY(!r.out.contains("bench scene="));
        };
        check({"--sizes", "1"}, "--sizes");
        check({"--sizes", "8,,16"}, "comma-separated");
        check({"--threads", "0"}, "--threads");
        check({"--seconds", "-1"}, "--seconds");
        check({"--repeat", "0"}, "--repeat");
        check({"--cases", "drape,sway"}, "--cases expects drape, swing or both");
        check({"--integrators", "no_such_integrator"}, "drape_no_such_integrator.yaml");
        check({"scene.yaml"}, "no scene file");
        // Scenes: an unknown name (the message lists the scenes there), a missing file, an
        // empty item, a duration out of range, a file that does not load.
        check({"--scenes", "sphere,no_such_scene"}, "unknown scene 'no_such_scene'");
        check({"--scenes", "no_such_scene"}, "sphere");
        check({"--scenes", "no/such/scene.yaml"}, "no scene file no/such/scene.yaml");
        check({"--scenes", "sphere,,ground"}, "comma-separated");
        check({"--scenes", "sphere:0"}, "between");
        check({"--scenes", QString::fromStdString(weft::test::dataPath("scenes/cli_bad.yaml"))},
              "cli_bad.yaml:");
    }

    // Scene files alone: no drape-N; each scene on each thread count for the simulated
    // seconds asked for, with the figures of drape-N's lines and the same on both counts.
    void timesSceneFiles() {
        const QString small = QString::fromStdString(weft::test::dataPath("scenes/cli_small.yaml"));
        const auto r = runCli({"bench", "--scenes", "sphere," + small, "--seconds", "0.05",
                               "--repeat", "2", "--threads", "1,2"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<Line> lines = benchLines(r.out);
        QCOMPARE(lines.size(), 4);
        const struct {
            const char* scene;
            const char* integrator;
            long long particles;
            double dt;
        } expected[] = {{"sphere", "xpbd", 40 * 40, 1 / 60.0},
                        {"cli_small", "semi_implicit_euler", 6 * 5, 0.001}};
        for (int k = 0; k < 4; ++k) {
            const Line& l = lines[k];
            const auto& e = expected[k / 2];
            QCOMPARE(l.scene, QString(e.scene));
            QCOMPARE(l.integrator, QString(e.integrator));
            QCOMPARE(l.threads, k % 2 + 1);
            QCOMPARE(l.particles, e.particles);
            QCOMPARE(l.steps, (long long)std::ceil(0.05 / e.dt - 1e-9));
            QVERIFY(std::abs(l.simS.toDouble() - double(l.steps) * e.dt) <= 1e-6);
            // Wall seconds per simulated second, to the digits each is printed with.
            QVERIFY2(
                std::abs(l.wallPerSimS * l.simS.toDouble() - l.wall) <= 0.0006 + 0.006 * l.wall,
                qPrintable(QString("%1 * %2 vs %3").arg(l.wallPerSimS).arg(l.simS).arg(l.wall)));
            QCOMPARE(l.pairs, 0LL);
            QVERIFY(l.max < 0.5);
        }
        QCOMPARE(lines[0].maxStrain, lines[1].maxStrain);
        QCOMPARE(lines[2].meanStrain, lines[3].meanStrain);
        QVERIFY(r.out.contains(
            QRegularExpression(R"(\nscene +integrator +threads .* pairs +energy kept\n)")));
    }

    // A duration per scene (NAME:SECONDS) wins over --seconds, which wins over the default
    // 3 s; drape-N runs too when --sizes asks for it.
    void durationsAndDrapeTogether() {
        const QString small = QString::fromStdString(weft::test::dataPath("scenes/cli_small.yaml"));
        auto r =
            runCli({"bench", "--scenes", small + ":0.02," + small, "--sizes", "8", "--integrators",
                    "semi_implicit_euler", "--seconds", "0.01", "--repeat", "1", "--threads", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QList<Line> lines = benchLines(r.out);
        QCOMPARE(lines.size(), 3);
        QCOMPARE(lines[0].scene, QString("drape-8"));
        QCOMPARE(lines[1].steps, 20LL);
        QCOMPARE(lines[2].steps, 10LL);
        r = runCli({"bench", "--scenes", small, "--repeat", "1", "--threads", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        lines = benchLines(r.out);
        QCOMPARE(lines.size(), 1);
        QCOMPARE(lines[0].steps, 3000LL);
    }

    // Two triangles of one mesh that cross each other (not joined by the mesh), in a scene
    // without forces: one intersecting pair at the end.
    void countsIntersectingPairs() {
        QTemporaryDir dir;
        QFile mesh(dir.filePath("crossing.obj"));
        QVERIFY(mesh.open(QIODevice::WriteOnly));
        // (0,0,0) (4,0,0) (0,4,0) in the plane z = 0, pierced at (1, 1, 0) by the other.
        mesh.write("v 0 0 0\nv 4 0 0\nv 0 4 0\nv 1 1 -1\nv 1 1 1\nv 3 3 0\nf 1 2 3\nf 4 5 6\n");
        mesh.close();
        QFile scene(dir.filePath("crossing.yaml"));
        QVERIFY(scene.open(QIODevice::WriteOnly));
        scene.write("weft: 1\ncloth: {mesh: crossing.obj}\n"
                    "integrator: {type: semi_implicit_euler, dt: 0.01}\n");
        scene.close();
        const auto r = runCli({"bench", "--scenes", dir.filePath("crossing.yaml"), "--seconds",
                               "0.1", "--repeat", "1", "--threads", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<Line> lines = benchLines(r.out);
        QCOMPARE(lines.size(), 1);
        QCOMPARE(lines[0].scene, QString("crossing"));
        QCOMPARE(lines[0].particles, 6LL);
        QCOMPARE(lines[0].pairs, 1LL);
    }

    // A preset whose integrator no plugin provides is skipped with a note; the others run.
    void skipsPresetsOfMissingIntegrators() {
        QTemporaryDir dir;
        QVERIFY(QFile::copy(sourcePreset("drape_semi_implicit_euler.yaml"),
                            dir.filePath("drape_semi_implicit_euler.yaml")));
        QFile orphan(dir.filePath("drape_no_such_integrator.yaml"));
        QVERIFY(orphan.open(QIODevice::WriteOnly));
        orphan.write("weft: 1\ncloth: {grid: {}}\nintegrator: {type: no_such_integrator}\n");
        orphan.close();
        const auto r = runCli({"bench", "--presets", dir.path(), "--sizes", "8", "--threads", "1",
                               "--seconds", "0.005", "--repeat", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("skipping") && r.err.contains("no_such_integrator"),
                 qPrintable(r.err));
        const QList<Line> lines = benchLines(r.out);
        QCOMPARE(lines.size(), 1);
        QCOMPARE(lines[0].integrator, QString("semi_implicit_euler"));
        QCOMPARE(lines[0].threads, 1);
    }

    // drape-N is pinned through the preset's pins constraint; a preset without one is bad
    // input, named in the message. So is a folder without any preset.
    void presetsNeedPins() {
        QTemporaryDir dir;
        QFile preset(dir.filePath("drape_semi_implicit_euler.yaml"));
        QVERIFY(preset.open(QIODevice::WriteOnly));
        preset.write(
            "weft: 1\ncloth: {grid: {}}\nintegrator: {type: semi_implicit_euler, dt: 0.0001}\n"
            "forces: [{type: springs}, {type: gravity}]\n");
        preset.close();
        auto r = runCli({"bench", "--presets", dir.path(), "--sizes", "8", "--seconds", "0.001",
                         "--repeat", "1"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("drape_semi_implicit_euler.yaml") &&
                     r.err.contains("no pins constraint"),
                 qPrintable(r.err));
        QTemporaryDir empty;
        r = runCli({"bench", "--presets", empty.path()});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("no preset to run"), qPrintable(r.err));
    }

    // A third-party plugin's pins (`clamps`) and springs (`tendons`) are found through their
    // roles: drape-N pins its corners through the clamps, and xpbd solves the tendons as its
    // constraints. The same drape with the standard pins and springs gives the same
    // strains to the last printed digit, on 1 and 2 threads.
    void thirdPartyRolesBenchLikeTheStandardOnes() {
        QFile source(sourcePreset("drape_xpbd.yaml"));
        QVERIFY(source.open(QIODevice::ReadOnly));
        const QString standard = QString::fromUtf8(source.readAll());
        QVERIFY(standard.contains("{type: pins, vertices: [0, 63]}") &&
                standard.contains("{type: springs}"));
        QString thirdParty = standard;
        thirdParty.replace("{type: pins, vertices: [0, 63]}", "{type: clamps}");
        thirdParty.replace("{type: springs}", "{type: tendons}");
        const auto bench = [](const QString& preset) {
            QTemporaryDir dir;
            QFile file(dir.filePath("drape_xpbd.yaml"));
            if (!file.open(QIODevice::WriteOnly)) return QList<Line>{};
            file.write(preset.toUtf8());
            file.close();
            const auto r =
                runCli({"bench", "--plugin-dir", QString(WEFT_TEST_PLUGIN_DIR) + "/third_party",
                        "--presets", dir.path(), "--sizes", "16", "--seconds", "0.5", "--repeat",
                        "1"});
            if (r.exitCode != 0) qWarning("%s", qPrintable(r.err));
            return benchLines(r.out);
        };
        const QList<Line> expected = bench(standard), seen = bench(thirdParty);
        QCOMPARE(expected.size(), 2);
        QCOMPARE(seen.size(), 2);
        for (int k = 0; k < 2; ++k) {
            QCOMPARE(seen[k].threads, expected[k].threads);
            QCOMPARE(seen[k].springs, expected[k].springs);
            QCOMPARE(seen[k].steps, expected[k].steps);
            QCOMPARE(seen[k].maxStrain, expected[k].maxStrain);
            QCOMPARE(seen[k].meanStrain, expected[k].meanStrain);
            // A drape held at its corners: strained, not fallen away unstrained.
            QVERIFY(seen[k].max > 1e-5 && seen[k].max < 0.05);
        }
    }
};

QTEST_GUILESS_MAIN(TestBench)
#include "test_bench.moc"
