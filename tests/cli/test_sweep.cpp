// `weft sweep` run as a user runs it, checked against truths of its own: each run's figures
// and statistics against a separate `weft run` of the run's resolved scene and of the command
// line `--commands` prints for it; the input files' SHA-256 against Qt's; the same bits with
// one process and with two; a run that diverges recorded as failed while the others go on;
// --resume running only what is not done; every bad input refused with file:line, exit 2 and
// nothing written.

#include "TestSupport.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using weft::test::dataPath;
using weft::test::runCli;

namespace {

QByteArray readBytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

void writeText(const QString& path, const QString& text) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(text.toUtf8());
}

// A folder with the small test curtain (30 particles, 1 ms steps) and a sweep file beside it.
struct SweepFolder {
    QTemporaryDir dir;
    QString sweep;
    explicit SweepFolder(const QString& sweepText, const QString& name = "sweep.yaml") {
        QFile::copy(QString::fromStdString(dataPath("scenes/cli_small.yaml")),
                    dir.filePath("small.yaml"));
        sweep = dir.filePath(name);
        writeText(sweep, sweepText);
    }
    QString out(const QString& name = "out") const { return dir.filePath(name); }
};

QJsonObject manifest(const QString& runFolder) {
    return QJsonDocument::fromJson(readBytes(runFolder + "/manifest.json")).object();
}

// The manifest without what differs from one execution to the next.
QJsonObject withoutTiming(QJsonObject object) {
    object.remove("timing");
    return object;
}

const char* kGrid = "weft_sweep: 1\n"
                    "scene: small.yaml\n"
                    "duration: 0.1\n"
                    "vary:\n"
                    "  springs.stiffness_scale: [0.5, 1, 2]\n"
                    "  gravity.g: [[0, -9.81, 0], [0, -1.62, 0]]\n"
                    "keep: [stats, frames.pc2, last_frame]\n"
                    "every: 20\n";

}  // namespace

class TestSweep : public QObject {
    Q_OBJECT
    // The sweep, run once with two processes: several tests read its folder.
    std::unique_ptr<SweepFolder> grid_;

private slots:
    void initTestCase() {
        grid_ = std::make_unique<SweepFolder>(kGrid);
        const auto r = runCli({"sweep", grid_->sweep, "--out", grid_->out(), "--jobs", "2"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains("6 runs: 6 done, 0 failed"), qPrintable(r.out));
    }

    // The form: 3 x 2 runs, the last parameter varying fastest, each folder holding
    // the resolved scene, what `keep` asks for and a manifest whose figures are those of a
    // separate `weft run` of that scene.
    void aGridRunsEveryCombinationWithAManifestEach() {
        const SweepFolder& folder = *grid_;
        const double scales[] = {0.5, 0.5, 1, 1, 2, 2};
        const double gravity[] = {-9.81, -1.62, -9.81, -1.62, -9.81, -1.62};
        for (int k = 0; k < 6; ++k) {
            const QString run = folder.out() + QString("/run_%1").arg(k, 5, 10, QChar('0'));
            const QJsonObject m = manifest(run);
            QCOMPARE(m["index"].toInt(), k);
            QCOMPARE(m["status"].toString(), QString("done"));
            QCOMPARE(m["exit_code"].toInt(), 0);
            QCOMPARE(m["threads"].toInt(), 1);
            QCOMPARE(m["sweep"].toObject()["runs"].toInt(), 6);
            const QJsonObject parameters = m["parameters"].toObject();
            QCOMPARE(parameters["springs.stiffness_scale"].toDouble(), scales[k]);
            QCOMPARE(parameters["gravity.g"].toArray()[1].toDouble(), gravity[k]);
            QVERIFY(!m["weft"].toObject()["version"].toString().isEmpty());
            QVERIFY(m["weft"].toObject()["build_key"].toString().startsWith("weft "));
            QVERIFY(m["timing"].toObject()["start"].toString().endsWith("Z"));
            QVERIFY(m["timing"].toObject()["wall_s"].toDouble() > 0);
            // Every input named, with the digest Qt computes of it.
            QStringList roles;
            for (const auto& input : m["inputs"].toArray()) {
                const QJsonObject i = input.toObject();
                roles << i["role"].toString();
                const QByteArray digest =
                    QCryptographicHash::hash(readBytes(folder.dir.filePath(i["path"].toString())),
                                             QCryptographicHash::Sha256);
                QCOMPARE(i["sha256"].toString(), QString::fromLatin1(digest.toHex()));
            }
            QCOMPARE(roles, (QStringList{"sweep", "scene"}));
            QStringList files;
            for (const auto& file : m["files"].toArray()) {
                files << file.toString();
                QVERIFY2(QFile::exists(run + "/" + file.toString()), qPrintable(file.toString()));
            }
            QCOMPARE(files,
                     (QStringList{"scene.yaml", "stats.csv", "frames.pc2", "last_frame.obj"}));

            // The independent run: the resolved scene, simulated by `weft run` apart.
            const QString stats = folder.dir.filePath(QString("apart_%1.csv").arg(k));
            const auto apart = runCli({"run", run + "/scene.yaml", "--duration", "0.1", "--stats",
                                       stats, "--every", "20", "--quiet"});
            QVERIFY2(apart.exitCode == 0, qPrintable(apart.err));
            QCOMPARE(readBytes(run + "/stats.csv"), readBytes(stats));
            const QStringList last =
                QString::fromUtf8(readBytes(stats)).trimmed().split('\n').last().split(',');
            const QJsonObject figures = m["figures"].toObject();
            QCOMPARE(figures["steps"].toInt(), 100);
            QCOMPARE(last[1].toInt(), 100);
            QCOMPARE(figures["particles"].toInt(), 30);
            QCOMPARE(figures["springs"].toInt(), 127);
            QVERIFY2(apart.out.contains("30 particles, 127 springs"), qPrintable(apart.out));
            const auto close = [](double a, double b) {
                return std::abs(a - b) <= 1e-8 * std::abs(b) + 1e-12;
            };
            QVERIFY(close(figures["time"].toDouble(), last[2].toDouble()));
            QVERIFY(close(figures["kinetic_energy"].toDouble(), last[3].toDouble()));
            QVERIFY(close(figures["potential_energy"].toDouble(), last[4].toDouble()));
            QVERIFY(close(figures["max_strain"].toDouble(), last[5].toDouble()));
            QVERIFY(close(figures["lowest_y"].toDouble(), last[8].toDouble()));
        }
        // Softer springs stretch more; weaker gravity stretches less.
        const auto strain = [&](int k) {
            return manifest(folder.out() + QString("/run_%1").arg(k, 5, 10, QChar('0')))["figures"]
                .toObject()["max_strain"]
                .toDouble();
        };
        QVERIFY(strain(0) > strain(4));
        QVERIFY(strain(1) < strain(0));

        const QStringList summary =
            QString::fromUtf8(readBytes(folder.out() + "/summary.csv")).trimmed().split('\n');
        QCOMPARE(summary.size(), 7);
        QVERIFY2(summary[0].startsWith("index,run,status,exit_code,springs.stiffness_scale,"
                                       "gravity.g.x,gravity.g.y,gravity.g.z,time,steps"),
                 qPrintable(summary[0]));
        QVERIFY2(summary[2].startsWith("1,run_00001,done,0,0.5,0,-1.62,0,"),
                 qPrintable(summary[2]));
    }

    // One process or two: the same bits in every file but the manifests' timing.
    void oneProcessOrTwoGiveTheSameBits() {
        const SweepFolder& folder = *grid_;
        QCOMPARE(
            runCli({"sweep", folder.sweep, "--out", folder.out("one"), "--jobs", "1"}).exitCode, 0);
        QCOMPARE(readBytes(folder.out("one") + "/summary.csv"),
                 readBytes(folder.out() + "/summary.csv"));
        for (int k = 0; k < 6; ++k) {
            const QString name = QString("/run_%1").arg(k, 5, 10, QChar('0'));
            QCOMPARE(withoutTiming(manifest(folder.out("one") + name)),
                     withoutTiming(manifest(folder.out() + name)));
            for (const char* file : {"/scene.yaml", "/stats.csv", "/frames.pc2", "/last_frame.obj"})
                QVERIFY2(readBytes(folder.out("one") + name + file) ==
                             readBytes(folder.out() + name + file),
                         qPrintable(name + file));
        }
    }

    // The command line printed for a run writes the statistics the sweep's run wrote.
    void commandsPrintASelfContainedRunEach() {
        const SweepFolder& folder = *grid_;
        const auto r =
            runCli({"sweep", folder.sweep, "--out", folder.out("commands"), "--commands"});
        QCOMPARE(r.exitCode, 0);
        const QStringList lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 6);
        QVERIFY2(lines[5].contains("--set springs.stiffness_scale=2 --set gravity.g=0,-1.62,0"),
                 qPrintable(lines[5]));
        QVERIFY(!QDir(folder.out("commands")).exists());  // printing writes nothing
        QProcess shell;
        shell.start("sh", {"-c", lines[5]});
        QVERIFY(shell.waitForFinished(60000));
        QCOMPARE(shell.exitCode(), 0);
        QCOMPARE(readBytes(folder.out("commands") + "/run_00005/stats.csv"),
                 readBytes(folder.out() + "/run_00005/stats.csv"));
        QCOMPARE(readBytes(folder.out("commands") + "/run_00005/frames.pc2"),
                 readBytes(folder.out() + "/run_00005/frames.pc2"));
    }

    // Springs 1000 times stiffer make the explicit steps diverge: that run fails with its
    // message, the other is done, and the sweep says so with exit code 1.
    void aFailedRunIsRecordedAndTheSweepGoesOn() {
        SweepFolder folder("weft_sweep: 1\nscene: small.yaml\nduration: 0.5\n"
                           "vary:\n  springs.stiffness_scale: [1000, 1]\nkeep: [stats]\n");
        const auto r = runCli({"sweep", folder.sweep, "--out", folder.out()});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.out.contains("2 runs: 1 done, 1 failed"), qPrintable(r.out));
        const QJsonObject failed = manifest(folder.out() + "/run_00000");
        QCOMPARE(failed["status"].toString(), QString("failed"));
        QCOMPARE(failed["exit_code"].toInt(), 1);
        QVERIFY2(failed["message"].toString().contains("non-finite"),
                 qPrintable(failed["message"].toString()));
        QVERIFY(failed["figures"].isNull());
        QCOMPARE(manifest(folder.out() + "/run_00001")["status"].toString(), QString("done"));
        const QString summary = QString::fromUtf8(readBytes(folder.out() + "/summary.csv"));
        QVERIFY2(summary.contains("\n0,run_00000,failed,1,1000,"), qPrintable(summary));
        QVERIFY2(summary.contains("\n1,run_00001,done,0,1,"), qPrintable(summary));
    }

    // Pins on vertex 99 of a 30-particle cloth: that run's scene is bad input (exit code 2,
    // the message placed in its resolved scene), the other run is done.
    void aRunOfBadInputIsRecordedAndTheSweepGoesOn() {
        SweepFolder folder("weft_sweep: 1\nscene: small.yaml\nsteps: 5\n"
                           "vary:\n  pins.vertices: [[0, 99], [0, 4]]\n");
        const auto r = runCli({"sweep", folder.sweep, "--out", folder.out()});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.out.contains("2 runs: 1 done, 1 failed"), qPrintable(r.out + r.err));
        const QJsonObject bad = manifest(folder.out() + "/run_00000");
        QCOMPARE(bad["status"].toString(), QString("failed"));
        QCOMPARE(bad["exit_code"].toInt(), 2);
        QVERIFY2(bad["message"].toString().contains(
                     QRegularExpression("^run_00000/scene.yaml:\\d+:\\d+: pins.vertices: .*99")),
                 qPrintable(bad["message"].toString()));
        QCOMPARE(manifest(folder.out() + "/run_00001")["status"].toString(), QString("done"));
    }

    // A plugin that aborts the process takes its run down, not the sweep: the run's manifest,
    // written by the sweep, names the signal, and the next run is done.
    void aCrashedRunIsRecordedAndTheSweepGoesOn() {
        SweepFolder folder("weft_sweep: 1\nscene: crash.yaml\nsteps: 20\n"
                           "vary:\n  crash.at_step: [5, 1000]\n");
        // The crashing force goes beside the scene's others.
        QString scene = QString::fromUtf8(readBytes(folder.dir.filePath("small.yaml")));
        scene.replace("forces:\n", "forces:\n  - {type: fake_crashing_force, name: crash}\n");
        writeText(folder.dir.filePath("crash.yaml"), scene);
        const QString plugins = QStringLiteral(WEFT_TEST_PLUGIN_DIR) + "/failing";
        const auto r =
            runCli({"sweep", folder.sweep, "--out", folder.out(), "--plugin-dir", plugins});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.out.contains("2 runs: 1 done, 1 failed"), qPrintable(r.out + r.err));
        const QJsonObject crashed = manifest(folder.out() + "/run_00000");
        QCOMPARE(crashed["status"].toString(), QString("failed"));
        QVERIFY2(crashed["message"].toString().contains("killed by signal 6"),
                 qPrintable(crashed["message"].toString()));
        QCOMPARE(crashed["parameters"].toObject()["crash.at_step"].toInt(), 5);
        QCOMPARE(manifest(folder.out() + "/run_00001")["status"].toString(), QString("done"));
    }

    // --resume reruns what is not done (a failed run, a run without its manifest) and leaves
    // the rest as it was, timing and all.
    void resumeRunsOnlyWhatIsNotDone() {
        SweepFolder folder("weft_sweep: 1\nscene: small.yaml\nduration: 0.05\n"
                           "vary:\n  springs.stiffness_scale: [0.5, 1, 2]\n");
        QCOMPARE(runCli({"sweep", folder.sweep, "--out", folder.out()}).exitCode, 0);
        const QByteArray kept = readBytes(folder.out() + "/run_00000/manifest.json");
        const QByteArray rerun = readBytes(folder.out() + "/run_00002/manifest.json");
        QVERIFY(QFile::remove(folder.out() + "/run_00001/manifest.json"));
        const auto r = runCli({"sweep", folder.sweep, "--out", folder.out(), "--resume"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains("3 runs: 3 done") && r.out.contains("2 done before, skipped"),
                 qPrintable(r.out));
        QCOMPARE(readBytes(folder.out() + "/run_00000/manifest.json"), kept);
        QCOMPARE(readBytes(folder.out() + "/run_00002/manifest.json"), rerun);
        QCOMPARE(manifest(folder.out() + "/run_00001")["status"].toString(), QString("done"));
        // Without --resume every run runs again.
        QCOMPARE(runCli({"sweep", folder.sweep, "--out", folder.out()}).exitCode, 0);
        QVERIFY(readBytes(folder.out() + "/run_00000/manifest.json") != kept);
    }

    // Ranges, log ranges, combinations crossed with the grid, and a seeded random sample that
    // is the same for the same seed and stays in its ranges.
    void rangesCombinationsAndRandomSampling() {
        SweepFolder grid("weft_sweep: 1\nscene: small.yaml\nsteps: 3\n"
                         "combinations:\n  - {gravity.g: [0, -1, 0], pins.enabled: true}\n"
                         "  - {gravity.g: [0, -2, 0], pins.enabled: false}\n"
                         "vary:\n  integrator.dt: {from: 1e-5, to: 1e-3, count: 3, log: true}\n"
                         "  springs.damping_scale: {from: 0, to: 1, count: 5}\n");
        const auto r = runCli({"sweep", grid.sweep, "--commands"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 2 * 3 * 5);
        QVERIFY2(lines[0].contains("--set gravity.g=0,-1,0 --set pins.enabled=true "
                                   "--set integrator.dt=1e-05 --set springs.damping_scale=0 "),
                 qPrintable(lines[0]));
        QVERIFY2(lines[6].contains("--set integrator.dt=0.0001 --set springs.damping_scale=0.25 "),
                 qPrintable(lines[6]));
        QVERIFY2(lines[29].contains("--set gravity.g=0,-2,0 --set pins.enabled=false "
                                    "--set integrator.dt=0.001 --set springs.damping_scale=1 "),
                 qPrintable(lines[29]));

        const QString random = "weft_sweep: 1\nscene: small.yaml\nsteps: 3\n"
                               "sample: {random: 50, seed: %1}\n"
                               "vary:\n  springs.stiffness_scale: {from: 0.5, to: 2}\n"
                               "  pins.enabled: [true, false]\n";
        SweepFolder seven(random.arg(7)), again(random.arg(7), "again.yaml"), eight(random.arg(8));
        const auto a = runCli({"sweep", seven.sweep, "--commands"});
        const auto b = runCli({"sweep", again.sweep, "--commands"});
        const auto c = runCli({"sweep", eight.sweep, "--commands"});
        QCOMPARE(a.exitCode, 0);
        QCOMPARE(a.out.split('\n').size(), 51);
        // The values alone: the paths differ from one folder to the other.
        const auto settings = [](const QString& out) {
            QStringList sets;
            const QRegularExpression set("--set \\S+");
            for (auto it = set.globalMatch(out); it.hasNext();) sets << it.next().captured();
            return sets;
        };
        QCOMPARE(settings(a.out).size(), 100);
        QCOMPARE(settings(a.out), settings(b.out));
        QVERIFY(settings(a.out) != settings(c.out));
        const QRegularExpression scale("stiffness_scale=([0-9.e+-]+)");
        int enabled = 0;
        for (const QString& line : a.out.trimmed().split('\n')) {
            const double value = scale.match(line).captured(1).toDouble();
            QVERIFY2(value >= 0.5 && value <= 2, qPrintable(line));
            enabled += line.contains("pins.enabled=true");
        }
        QVERIFY2(enabled > 10 && enabled < 40, qPrintable(QString::number(enabled)));
    }

    // The cloth's fields vary like a component's parameters: each run's cloth is the grid its
    // parameters give (rows x 5 particles), in the run, in its resolved scene and in its
    // command line; a field the cloth does not have is refused at its line.
    void theClothsFieldsVaryToo() {
        SweepFolder folder("weft_sweep: 1\nscene: small.yaml\nsteps: 2\nvary:\n"
                           "  cloth.grid.rows: [3, 8]\n  cloth.bend.enabled: [false]\n");
        const auto r = runCli({"sweep", folder.sweep, "--out", folder.out(), "--jobs", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const auto& [run, rows] : {std::pair{0, 3}, std::pair{1, 8}}) {
            const QString runFolder = folder.out() + QString("/run_%1").arg(run, 5, 10, QChar('0'));
            QCOMPARE(manifest(runFolder)["figures"].toObject()["particles"].toInt(), rows * 5);
            const QString resolved = QString::fromUtf8(readBytes(runFolder + "/scene.yaml"));
            QVERIFY2(resolved.contains(QString("rows: %1").arg(rows)), qPrintable(resolved));
            QVERIFY2(resolved.contains("bend: false"), qPrintable(resolved));
        }
        const auto commands = runCli({"sweep", folder.sweep, "--commands"});
        QVERIFY2(commands.out.contains("--set cloth.grid.rows=8 --set cloth.bend.enabled=false"),
                 qPrintable(commands.out));

        SweepFolder bad("weft_sweep: 1\nscene: small.yaml\nsteps: 2\nvary:\n"
                        "  cloth.grid.row: [3, 8]\n");
        const auto refused = runCli({"sweep", bad.sweep, "--out", bad.out()});
        QCOMPARE(refused.exitCode, 2);
        QVERIFY2(refused.err.contains("sweep.yaml:5:") &&
                     refused.err.contains("the cloth has no field 'grid.row'"),
                 qPrintable(refused.err));
        QVERIFY(!QFileInfo::exists(bad.out()));
    }

    // A scene with a mesh file: the resolved scene names the mesh from the run's folder, and
    // loads there.
    void aResolvedSceneFindsItsMesh() {
        QTemporaryDir dir;
        const QString sweep = dir.filePath("skirt.yaml");
        writeText(sweep, "weft_sweep: 1\nscene: " +
                             QString::fromStdString(dataPath("scenes/export_skirt.yaml")) +
                             "\nsteps: 20\nvary:\n  ball.radius: [0.4, 0.6]\n");
        const auto r = runCli({"sweep", sweep, "--out", dir.filePath("out")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        const QJsonObject m = manifest(dir.filePath("out/run_00001"));
        QStringList roles;
        for (const auto& input : m["inputs"].toArray())
            roles << input.toObject()["role"].toString();
        QVERIFY2(roles.contains("cloth.mesh"), qPrintable(roles.join(",")));
        const auto apart = runCli({"validate", dir.filePath("out/run_00001/scene.yaml")});
        QVERIFY2(apart.exitCode == 0, qPrintable(apart.err));
    }

    // Each bad input: exit 2, the sweep file's line, and no output folder.
    void badInputIsRefusedWithItsLine_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("expected");
        const QString head = "weft_sweep: 1\nscene: small.yaml\nduration: 0.1\n";
        QTest::newRow("unknown parameter") << head + "vary:\n  springs.stiffnes_scale: [1, 2]\n"
                                           << 5 << "no parameter 'stiffnes_scale'";
        QTest::newRow("unknown component") << head + "vary:\n  wind.force: [[1, 0, 0]]\n"
                                           << 5 << "no component named 'wind'";
        QTest::newRow("empty list") << head + "vary:\n  springs.stiffness_scale: []\n"
                                    << 5 << "empty list";
        QTest::newRow("count of zero")
            << head + "vary:\n  springs.stiffness_scale: {from: 1, to: 2, count: 0}\n"
            << 5 << "count: must be at least 1";
        QTest::newRow("seed not an integer") << head + "sample: {random: 3, seed: 1.5}\nvary:\n  "
                                                       "springs.stiffness_scale: {from: 1, to: 2}\n"
                                             << 4 << "seed: expected an integer";
        QTest::newRow("value out of range") << head + "vary:\n  integrator.dt: [0.001, -1]\n"
                                            << 5 << "integrator.dt";
        QTest::newRow("too many runs")
            << head + "vary:\n  springs.stiffness_scale: {from: 1, to: 2, count: 1000}\n"
                      "  springs.damping_scale: {from: 1, to: 2, count: 101}\n"
            << 5 << "101000 runs, more than 100000: give --force";
        QTest::newRow("unknown export format") << head + "keep: [stats, frames.xyz]\n"
                                               << 4 << "keep: ";
        QTest::newRow("two exports") << head + "keep:\n  - frames.pc2\n  - frames.usda\n"
                                     << 6 << "one export per run";
        QTest::newRow("no version") << "scene: small.yaml\n" << 1 << "weft_sweep: 1";
        // Found by the sweep fuzzer: a list as a key aborted weft sweep.
        QTest::newRow("a list as a key")
            << head + "combinations:\n  - {[springs.stiffness_scale]: 1}\n"
            << 5 << "combinations: a key is a name, not a list or a map";
        QTest::newRow("a colon without a key") << head + ": 1\n" << 4 << "a `:` with no key";
    }
    void badInputIsRefusedWithItsLine() {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, expected);
        SweepFolder folder(text);
        for (const QStringList& mode :
             {QStringList{}, QStringList{"--commands"}, QStringList{"--slurm"}}) {
            const auto r = runCli(QStringList{"sweep", folder.sweep, "--out", folder.out()} + mode);
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains(QRegularExpression(QRegularExpression::escape(folder.sweep) +
                                                       ":" + QString::number(line) + ":\\d+: .*" +
                                                       QRegularExpression::escape(expected))),
                     qPrintable(r.err));
            QVERIFY(r.out.isEmpty());
            QVERIFY(!QDir(folder.out()).exists());
        }
    }

    // A folder that holds another sweep's runs is refused, and left as it was.
    void anOutputFolderOfAnotherSweepIsRefused() {
        SweepFolder folder("weft_sweep: 1\nscene: small.yaml\nsteps: 5\n"
                           "vary:\n  springs.stiffness_scale: [1]\n");
        QCOMPARE(runCli({"sweep", folder.sweep, "--out", folder.out()}).exitCode, 0);
        const QString other = folder.dir.filePath("other.yaml");
        writeText(other, "weft_sweep: 1\nscene: small.yaml\nsteps: 5\n"
                         "vary:\n  springs.stiffness_scale: [2]\n");
        const QStringList before =
            QDir(folder.out()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot);
        const QByteArray summary = readBytes(folder.out() + "/summary.csv");
        for (const QStringList& mode : {QStringList{}, QStringList{"--slurm"}}) {
            const auto r = runCli(QStringList{"sweep", other, "--out", folder.out()} + mode);
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains(
                         "run_00000/manifest.json:1:1: the output folder holds another sweep"),
                     qPrintable(r.err));
        }
        QCOMPARE(QDir(folder.out()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), before);
        QCOMPARE(readBytes(folder.out() + "/summary.csv"), summary);
    }

    // The job array script runs each index; --collect writes the summary a local sweep writes.
    void slurmScriptAndCollect() {
        const SweepFolder& folder = *grid_;
        const QString out = folder.out("slurm");
        const auto r = runCli({"sweep", folder.sweep, "--out", out, "--slurm", "--partition",
                               "batch", "--max-parallel", "3"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QString script = QString::fromUtf8(readBytes(out + "/sweep.sbatch"));
        QVERIFY2(script.contains("#SBATCH --array=0-5%3\n"), qPrintable(script));
        QVERIFY2(script.contains("#SBATCH --partition=batch\n"), qPrintable(script));
        QVERIFY2(script.contains("--index \"$SLURM_ARRAY_TASK_ID\""), qPrintable(script));
        QVERIFY(readBytes(out + "/summary.sbatch").contains("sweep --collect"));
        // The tasks' work, by hand: each index, then the summary.
        for (int k = 0; k < 6; ++k) {
            QProcess task;
            QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
            environment.insert("SLURM_ARRAY_TASK_ID", QString::number(k));
            task.setProcessEnvironment(environment);
            task.start("bash", {out + "/sweep.sbatch"});
            QVERIFY(task.waitForFinished(60000));
            QCOMPARE(task.exitCode(), 0);
        }
        QCOMPARE(runCli({"sweep", "--collect", out}).exitCode, 0);
        QCOMPARE(readBytes(out + "/summary.csv"), readBytes(folder.out() + "/summary.csv"));
    }
};

QTEST_GUILESS_MAIN(TestSweep)
#include "test_sweep.moc"
