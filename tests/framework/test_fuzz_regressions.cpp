// Every input that a fuzzer found to crash, hang or break an invariant, replayed through the
// fuzzer's own code path (tests/fuzz/SceneInput.h, MeshInput.h) after its fix: each must end
// in a clean refusal (a documented error with a message) or a clean load (a sound cloth).
// tests/data/fuzz_regressions/<fuzzer>/ holds the inputs, one file each, named after what
// they found; docs/reliability.md says how to add one.

#include "TestSupport.h"

#include "FuzzFinding.h"
#include "MeshInput.h"
#include "SceneInput.h"
#include "SweepInput.h"

#include <QDir>
#include <QFile>
#include <QtTest>

using namespace weft;
using namespace weft::fuzz;

namespace {

QString regressionFolder(const char* fuzzer) {
    return QString::fromStdString(test::dataPath("fuzz_regressions/")) + fuzzer;
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// One row per file of the fuzzers' folders, named after the file; a row without a file when
// none holds one (QtTest needs a row).
void addRows(std::initializer_list<const char*> fuzzers) {
    int rows = 0;
    for (const char* fuzzer : fuzzers) {
        const QDir dir(regressionFolder(fuzzer));
        for (const QString& name : dir.entryList(QDir::Files, QDir::Name)) {
            QTest::newRow(qPrintable(QString(fuzzer) + "/" + name)) << dir.filePath(name);
            ++rows;
        }
    }
    if (rows == 0) QTest::newRow("none") << QString();
}

void verifyClean(const InputResult& result) {
    QVERIFY(result.outcome != InputOutcome::Skipped || !result.message.empty());
    if (result.outcome == InputOutcome::Refused)
        QVERIFY2(!result.message.empty(), "a refusal without a message");
}

}  // namespace

class TestFuzzRegressions : public QObject {
    Q_OBJECT
private slots:
    // The path is not vacuous: a scene of scenes/ loads and steps, a broken one is refused.
    void theScenePathLoadsAndRefuses() {
        const std::string good =
            readAll(QString::fromStdString(test::scenePath("wind.yaml"))).toStdString();
        QVERIFY(!good.empty());
        const InputResult loaded = runSceneInput(good, test::plugins(), test::dataPath(""));
        QCOMPARE(inputOutcomeName(loaded.outcome), "loaded");
        const std::string broken = good.substr(0, good.find("integrator:"));
        const InputResult refused = runSceneInput(broken, test::plugins(), test::dataPath(""));
        QCOMPARE(inputOutcomeName(refused.outcome), "refused");
        QVERIFY2(QString::fromStdString(refused.message).contains("integrator"),
                 refused.message.c_str());
    }

    // A grid past the fuzz budget is not built: 300 x 300 = 90000 > 65536 particles.
    void aGridPastTheBudgetIsSkipped() {
        const std::string text = "weft: 1\ncloth: {grid: {rows: 300, cols: 300}}\n"
                                 "integrator: {type: semi_implicit_euler, dt: 0.001}\n";
        const InputResult result = runSceneInput(text, test::plugins(), test::dataPath(""));
        QCOMPARE(inputOutcomeName(result.outcome), "skipped");
    }

    // A mesh named outside the test data folder is never read.
    void aMeshOutsideTheDataFolderIsSkipped() {
        const std::string text = "weft: 1\ncloth: {mesh: ../../scenes/default.yaml}\n"
                                 "integrator: {type: semi_implicit_euler, dt: 0.001}\n";
        const InputResult result = runSceneInput(text, test::plugins(), test::dataPath(""));
        QCOMPARE(inputOutcomeName(result.outcome), "skipped");
    }

    // The sweep path is not vacuous either: the repository's sweep plans, a broken copy is
    // refused, and one whose base scene lies outside the repository is not read.
    void theSweepPathPlansAndRefuses() {
        const std::string folder = WEFT_SOURCE_DIR "/scenes/sweeps";
        const std::string good =
            readAll(QString::fromStdString(folder + "/curtain_stiffness_damping.yaml"))
                .toStdString();
        QVERIFY(!good.empty());
        const InputResult planned = runSweepInput(good, test::plugins(), folder, WEFT_SOURCE_DIR);
        QVERIFY2(planned.outcome == InputOutcome::Loaded, planned.message.c_str());
        std::string broken = good;
        broken.replace(broken.find("springs.damping_scale"), 7, "nosuch_");
        const InputResult refused = runSweepInput(broken, test::plugins(), folder, WEFT_SOURCE_DIR);
        QCOMPARE(inputOutcomeName(refused.outcome), "refused");
        QVERIFY2(QString::fromStdString(refused.message).contains("nosuch_"),
                 refused.message.c_str());
        const InputResult outside = runSweepInput("weft_sweep: 1\nscene: /etc/hostname\n",
                                                  test::plugins(), folder, WEFT_SOURCE_DIR);
        QCOMPARE(inputOutcomeName(outside.outcome), "skipped");
    }

    void theMeshPathLoadsAndRefuses() {
        const InputResult loaded = runMeshFile(test::dataPath("square_2x2.obj"));
        QCOMPARE(inputOutcomeName(loaded.outcome), "loaded");
        const InputResult refused = runMeshFile(test::dataPath("no_faces.obj"));
        QCOMPARE(inputOutcomeName(refused.outcome), "refused");
        // The bytes of a file, written to the scratch file, take the same path.
        const QByteArray bytes = readAll(QString::fromStdString(test::dataPath("square_2x2.obj")));
        const InputResult copied = runMeshInput(bytes.toStdString(), "obj");
        QCOMPARE(inputOutcomeName(copied.outcome), "loaded");
    }

    // The mesh fuzzers' hand-written seeds are sound meshes: each fuzzer starts from a file
    // that reaches the cloth, not one refused at its first byte.
    void theMeshSeedsLoad_data() {
        QTest::addColumn<QString>("file");
        const QDir seeds(QStringLiteral(WEFT_SOURCE_DIR "/tests/fuzz/seeds"));
        const QStringList meshes = seeds.entryList({"*.obj", "*.ply", "*.stl", "*.gltf", "*.glb"},
                                                   QDir::Files, QDir::Name);
        QVERIFY(meshes.contains("square.gltf") && meshes.contains("square.glb"));
        for (const QString& name : meshes) QTest::newRow(qPrintable(name)) << seeds.filePath(name);
    }
    void theMeshSeedsLoad() {
        QFETCH(QString, file);
        const InputResult result = runMeshFile(file.toStdString());
        QVERIFY2(result.outcome == InputOutcome::Loaded, result.message.c_str());
    }

    void sceneFindings_data() {
        QTest::addColumn<QString>("file");
        addRows({"scene"});
    }
    void sceneFindings() {
        QFETCH(QString, file);
        if (file.isEmpty()) QSKIP("no scene finding saved");
        const QByteArray bytes = readAll(file);
        try {
            verifyClean(runSceneInput(std::string_view(bytes.constData(), bytes.size()),
                                      test::plugins(), test::dataPath("")));
        } catch (const FuzzFinding& finding) {
            QFAIL(finding.what());
        }
    }

    void sweepFindings_data() {
        QTest::addColumn<QString>("file");
        addRows({"sweep"});
    }
    void sweepFindings() {
        QFETCH(QString, file);
        if (file.isEmpty()) QSKIP("no sweep finding saved");
        const QByteArray bytes = readAll(file);
        try {
            verifyClean(runSweepInput(std::string_view(bytes.constData(), bytes.size()),
                                      test::plugins(), WEFT_SOURCE_DIR "/scenes/sweeps",
                                      WEFT_SOURCE_DIR));
        } catch (const FuzzFinding& finding) {
            QFAIL(finding.what());
        }
    }

    void meshFindings_data() {
        QTest::addColumn<QString>("file");
        addRows({"mesh_obj", "mesh_ply", "mesh_stl", "mesh_gltf", "mesh_glb"});
    }
    void meshFindings() {
        QFETCH(QString, file);
        if (file.isEmpty()) QSKIP("no mesh finding saved");
        try {
            verifyClean(runMeshFile(file.toStdString()));
        } catch (const FuzzFinding& finding) {
            QFAIL(finding.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestFuzzRegressions)
#include "test_fuzz_regressions.moc"
