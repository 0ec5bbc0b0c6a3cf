// The weft command line, run as a user runs it: exit codes, messages, exported frames and
// statistics read back by an independent parser, `plugins --json` read by Qt's JSON parser.

#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

using weft::test::dataPath;
using weft::test::runCli;

namespace {

QString scene(const char* name) {
    return QString::fromStdString(dataPath(std::string("scenes/") + name));
}

// What an OBJ file holds, read without any Weft code.
struct ObjContents {
    int v = 0, vt = 0, vn = 0, f = 0;
    bool indicesValid = true;
    double minY = 1e30, maxY = -1e30;
};

ObjContents readObj(const QString& path) {
    ObjContents obj;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        obj.indicesValid = false;
        return obj;
    }
    QList<QStringList> faces;
    while (!file.atEnd()) {
        const QStringList parts =
            QString::fromUtf8(file.readLine()).trimmed().split(' ', Qt::SkipEmptyParts);
        if (parts.isEmpty()) continue;
        if (parts[0] == "v") {
            ++obj.v;
            const double y = parts.value(2).toDouble();
            obj.minY = std::min(obj.minY, y);
            obj.maxY = std::max(obj.maxY, y);
        } else if (parts[0] == "vt") {
            ++obj.vt;
        } else if (parts[0] == "vn") {
            ++obj.vn;
        } else if (parts[0] == "f") {
            ++obj.f;
            faces.append(parts.mid(1));
        }
    }
    for (const QStringList& face : faces) {
        if (face.size() != 3) obj.indicesValid = false;
        for (const QString& corner : face) {
            const QStringList ids = corner.split('/');
            if (ids.size() != 3) obj.indicesValid = false;
            const int limits[3] = {obj.v, obj.vt, obj.vn};
            for (int k = 0; k < ids.size() && k < 3; ++k) {
                bool ok = false;
                const int id = ids[k].toInt(&ok);
                if (!ok || id < 1 || id > limits[k]) obj.indicesValid = false;
            }
        }
    }
    return obj;
}

}  // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void noArgumentsIsBadInput() {
        const auto r = runCli({});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("usage: weft"));
    }

    void unknownCommandAndOptionsAreBadInput() {
        QCOMPARE(runCli({"fly"}).exitCode, 2);
        const auto r = runCli({"run", scene("cli_small.yaml"), "--stepz", "3"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("unknown option --stepz"), qPrintable(r.err));
        const auto both =
            runCli({"run", scene("cli_small.yaml"), "--steps", "3", "--duration", "1"});
        QCOMPARE(both.exitCode, 2);
        const auto negative = runCli({"run", scene("cli_small.yaml"), "--steps", "-3"});
        QCOMPARE(negative.exitCode, 2);
        QVERIFY2(negative.err.contains("--steps"), qPrintable(negative.err));
    }

    void missingSceneIsBadInput() {
        const auto r = runCli({"run", "no/such/scene.yaml"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("no/such/scene.yaml"), qPrintable(r.err));
    }

    void badSceneListsEveryErrorWithItsLocation() {
        const auto r = runCli({"validate", scene("cli_bad.yaml")});
        QCOMPARE(r.exitCode, 2);
        // mass: -1.0 on line 5, the two-element g on line 9.
        QVERIFY2(r.err.contains(QRegularExpression("cli_bad.yaml:5:\\d+: .*mass")),
                 qPrintable(r.err));
        QVERIFY2(r.err.contains(QRegularExpression("cli_bad.yaml:9:\\d+: .*g")), qPrintable(r.err));
        QCOMPARE(runCli({"run", scene("cli_bad.yaml")}).exitCode, 2);
    }

    void problemsFoundAfterLoadingPointAtTheFile() {
        const auto pins = runCli({"validate", scene("cli_bad_pins.yaml")});
        QCOMPARE(pins.exitCode, 2);
        // `vertices: [0, 16]` is on line 9, its value at column 28.
        QVERIFY2(
            pins.err.contains(QRegularExpression("cli_bad_pins.yaml:9:28: pins.vertices: .*16")),
            qPrintable(pins.err));
        const auto mesh = runCli({"run", scene("cli_missing_mesh.yaml")});
        QCOMPARE(mesh.exitCode, 2);
        QVERIFY2(
            mesh.err.contains(QRegularExpression("cli_missing_mesh.yaml:4:9: .*no_such_flag.obj")),
            qPrintable(mesh.err));
    }

    // `response: seed`, the old name of `stop`, on line 12 with its value at column 62: the
    // scene loads, and validate and run say where the old name is and what it now reads as.
    // Set to a current name, the parameter has nothing more to say.
    void anOldChoiceNameLoadsWithAWarning() {
        const QRegularExpression warning("cli_old_response.yaml:12:62: warning: ground.response: "
                                         "'seed' is the old name of 'stop'");
        const auto validate = runCli({"validate", scene("cli_old_response.yaml")});
        QCOMPARE(validate.exitCode, 0);
        QVERIFY2(validate.out.contains(": ok: 9 particles"), qPrintable(validate.out));
        QVERIFY2(validate.err.contains(warning), qPrintable(validate.err));
        const auto run =
            runCli({"run", scene("cli_old_response.yaml"), "--steps", "10", "--quiet"});
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.err.contains(warning), qPrintable(run.err));
        const auto current =
            runCli({"validate", scene("cli_old_response.yaml"), "--set", "ground.response=stop"});
        QCOMPARE(current.exitCode, 0);
        QVERIFY2(!current.err.contains("warning"), qPrintable(current.err));
    }

    void validateAcceptsAGoodScene() {
        const auto r = runCli({"validate", scene("cli_small.yaml")});
        QCOMPARE(r.exitCode, 0);
        // 6 x 5 grid: 30 particles; structural 6*4 + 5*5 = 49, shear 2*5*4 = 40,
        // bend 6*3 + 5*4 = 38: 127 springs.
        QVERIFY2(r.out.contains("30 particles, 127 springs"), qPrintable(r.out));
    }

    void setChangesAParameterAndRefusesBadOnes() {
        const auto bad =
            runCli({"run", scene("cli_small.yaml"), "--steps", "1", "--set", "gravity.g=1,2"});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains("gravity.g"), qPrintable(bad.err));
        const auto unknown =
            runCli({"run", scene("cli_small.yaml"), "--steps", "1", "--set", "wind.force=1,2,3"});
        QCOMPARE(unknown.exitCode, 2);
        QVERIFY2(unknown.err.contains("no component named 'wind'"), qPrintable(unknown.err));
        // Without its gravity the cloth stays where it is: the lowest point keeps y = -1.
        QTemporaryDir dir;
        const QString stats = dir.filePath("still.csv");
        const auto off =
            runCli({"run", scene("cli_small.yaml"), "--steps", "50", "--set",
                    "gravity.enabled=false", "--stats", stats, "--every", "50", "--quiet"});
        QCOMPARE(off.exitCode, 0);
        QFile csv(stats);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList rows = QString::fromUtf8(csv.readAll()).trimmed().split('\n');
        QCOMPARE(rows.size(), 3);
        QVERIFY(qAbs(rows[2].split(',')[8].toDouble() + 1.0) < 1e-6);
        const auto range =
            runCli({"run", scene("cli_small.yaml"), "--steps", "1", "--set", "integrator.dt=-1"});
        QCOMPARE(range.exitCode, 2);
        QVERIFY2(range.err.contains("out of range"), qPrintable(range.err));
    }

    void runExportsFramesThatParseBack() {
        QTemporaryDir dir;
        const QString out = dir.filePath("frames");
        const QString stats = dir.filePath("stats.csv");
        const auto r = runCli({"run", scene("cli_small.yaml"), "--steps", "100", "--export", out,
                               "--every", "25", "--stats", stats, "--quiet"});
        QCOMPARE(r.exitCode, 0);
        // Frame 0 is the initial state, then steps 25, 50, 75, 100.
        const QStringList frames = QDir(out).entryList({"frame_*.obj"}, QDir::Files, QDir::Name);
        QCOMPARE(frames, (QStringList{"frame_00000.obj", "frame_00001.obj", "frame_00002.obj",
                                      "frame_00003.obj", "frame_00004.obj"}));
        for (const QString& frame : frames) {
            const ObjContents obj = readObj(out + "/" + frame);
            QCOMPARE(obj.v, 30);
            QCOMPARE(obj.vt, 30);
            QCOMPARE(obj.vn, 30);
            QCOMPARE(obj.f, 2 * 5 * 4);  // two triangles per quad
            QVERIFY(obj.indicesValid);
        }
        // The initial grid spans y from 0 down to -1; under gravity the cloth sags.
        const ObjContents first = readObj(out + "/frame_00000.obj");
        QVERIFY(qAbs(first.maxY - 0.0) < 1e-6 && qAbs(first.minY + 1.0) < 1e-6);
        QVERIFY(readObj(out + "/frame_00004.obj").minY < -1.0);

        QFile csv(stats);
        QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString::fromUtf8(csv.readAll()).trimmed().split('\n');
        QCOMPARE(lines.size(), 6);
        QVERIFY(lines[0].startsWith("frame,step,time,kinetic_energy"));
        const QStringList last = lines[5].split(',');
        QCOMPARE(last[1], QString("100"));
        QVERIFY(qAbs(last[2].toDouble() - 0.1) < 1e-9);     // 100 steps of 1 ms
        QVERIFY(lines[1].split(',')[3].toDouble() == 0.0);  // released at rest
        QVERIFY(last[3].toDouble() > 0.0);

        QVERIFY2(r.out.contains("30 particles, 127 springs"), qPrintable(r.out));
        QVERIFY2(r.out.contains("100 steps"), qPrintable(r.out));
    }

    void aDivergingSimulationExitsOneNamingTheStep() {
        const auto r = runCli({"run", scene("cli_explodes.yaml"), "--duration", "10", "--quiet"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QRegularExpression("step \\d+")), qPrintable(r.err));
        QVERIFY2(r.err.contains("non-finite"), qPrintable(r.err));
        QVERIFY2(r.err.contains("particle"), qPrintable(r.err));
    }

    void pluginsJsonDescribesEveryComponent() {
        const auto r = runCli({"plugins", "--json"});
        QCOMPARE(r.exitCode, 0);
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        const QJsonArray plugins = doc.object()["plugins"].toArray();
        QVERIFY(!plugins.isEmpty());
        for (const auto& p : plugins)
            QCOMPARE(p.toObject()["status"].toString(), QString("loaded"));
        bool sawDt = false;
        for (const auto& c : doc.object()["components"].toArray()) {
            const QJsonObject component = c.toObject();
            QVERIFY(!component["description"].toString().isEmpty());
            if (component["type"].toString() != "semi_implicit_euler") continue;
            QCOMPARE(component["kind"].toString(), QString("integrator"));
            for (const auto& param : component["parameters"].toArray()) {
                const QJsonObject spec = param.toObject();
                if (spec["name"].toString() != "dt") continue;
                sawDt = true;
                QCOMPARE(spec["type"].toString(), QString("real"));
                QCOMPARE(spec["unit"].toString(), QString("s"));
                QVERIFY(spec["min"].toDouble() > 0);
                QVERIFY(!spec["help"].toString().isEmpty());
            }
        }
        QVERIFY(sawDt);
    }

    void pluginsTextListsFilesAndTypes() {
        const auto r = runCli({"plugins"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("Plugin files:"));
        QVERIFY(r.out.contains("springs [force]"));
        QVERIFY(r.out.contains("action release"));
    }

    void aBrokenPluginDirectoryIsReported() {
        const auto r = runCli({"plugins", "--plugin-dir", WEFT_TEST_PLUGIN_DIR});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.out.contains("ABI mismatch"), qPrintable(r.out));
        QVERIFY2(r.out.contains("not a plugin"), qPrintable(r.out));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
