// The bad-input corpus (tests/data/bad) through the editor's open action, one row per case.
// A refused case fails with the case's message and leaves the open scene exactly as it was:
// the same file, components, parameter values and cloth state, still clean, no new scene
// announced. Cases that load show their warnings and the cloth the case describes; cases that
// fail while running pause the simulation with the message and keep the scene.

#include "AnimationExportJob.h"
#include "BadInputCorpus.h"
#include "EditorDocument.h"
#include "ReceivedSignals.h"
#include "TestSupport.h"

#include <weft/SceneIO.h>

#include <QDir>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace weft;
using namespace weft::editor;
using weft::test::BadInputCase;
using weft::test::badInputCases;

namespace {

QString goodScene() { return QString::fromStdString(test::dataPath("scenes/cli_small.yaml")); }

// Everything that "the current scene, intact" means.
struct DocumentState {
    QString filePath;
    bool modified = false;
    int undoCount = 0;
    QStringList components;  // kind, type, name and enabled of each, in scene order
    std::string yaml;        // the scene as saving would write it: every parameter value
    std::vector<Vec3> x, v;  // the running cloth
    std::int64_t steps = 0;
    double time = 0;
};

DocumentState stateOf(EditorDocument& doc) {
    DocumentState s;
    s.filePath = doc.filePath();
    s.modified = doc.isModified();
    s.undoCount = doc.undoStack().count();
    doc.controller().locked([&] {
        for (const Component* c : doc.scene().components())
            s.components << QString("%1 %2 %3 %4")
                                .arg(componentKindName(c->kind()),
                                     QString::fromStdString(c->type()),
                                     QString::fromStdString(c->name()))
                                .arg(c->enabled());
        s.yaml = sceneToYaml(doc.scene());
        const Simulation& simulation = doc.controller().simulation();
        s.x = simulation.cloth().x;
        s.v = simulation.cloth().v;
        s.steps = simulation.steps();
        s.time = simulation.time();
    });
    return s;
}

void compareStates(const DocumentState& a, const DocumentState& b) {
    QCOMPARE(a.filePath, b.filePath);
    QCOMPARE(a.modified, b.modified);
    QCOMPARE(a.undoCount, b.undoCount);
    QCOMPARE(a.components, b.components);
    QCOMPARE(a.yaml, b.yaml);
    QCOMPARE(a.steps, b.steps);
    QCOMPARE(a.time, b.time);
    QVERIFY(a.x == b.x);  // bit for bit: nothing stepped or rebuilt the cloth
    QVERIFY(a.v == b.v);
}

// The standard plugins, after the case's own in a folder searched first (as --plugin-dir).
std::unique_ptr<Registry> registryFor(const BadInputCase& c, const QString& folder) {
    auto registry = std::make_unique<Registry>();
    if (!c.plugins.isEmpty() || !c.pluginFiles.isEmpty())
        registry->loadDirectories({folder.toStdString()});
    registry->loadDirectories({Registry::builtinPluginDirectory()});
    return registry;
}

// "P particles, S springs, T triangles" of the cloth now running.
QString clothCounts(EditorDocument& doc) {
    return doc.controller().locked([&] {
        const Cloth& cloth = doc.controller().simulation().cloth();
        return QString("%1 particles, %2 springs, %3 triangles")
            .arg(cloth.particleCount())
            .arg(cloth.springs.size())
            .arg(cloth.triangles.size());
    });
}

}  // namespace

class TestBadInputs : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void open_data() {
        QTest::addColumn<int>("index");
        const auto& cases = badInputCases();
        for (std::size_t k = 0; k < cases.size(); ++k)
            QTest::newRow(qPrintable(cases[k].name)) << int(k);
    }

    void open() {
        QFETCH(int, index);
        const BadInputCase& c = badInputCases()[std::size_t(index)];
        QTemporaryDir plugins;
        QString error;
        QVERIFY2(test::fillPluginFolder(c, plugins.path(), &error), qPrintable(error));
        const auto registry = registryFor(c, plugins.path());
        EditorDocument doc(*registry);
        QVERIFY2(doc.open(goodScene(), &error), qPrintable(error));
        // Mid-run, so that a reset or a rebuild of the current cloth would show.
        for (int k = 0; k < 3; ++k) doc.controller().stepOnce();
        const DocumentState before = stateOf(doc);
        QCOMPARE(before.steps, std::int64_t(3));
        QSignalSpy replaced(&doc, &EditorDocument::sceneReplaced);

        error.clear();
        const bool opened = doc.open(c.file, &error);
        if (c.outcome == "refused") {
            QVERIFY2(!opened, qPrintable(c.name));
            QVERIFY2(!test::matchingLine(c, error).isEmpty(), qPrintable(c.name + ": " + error));
            QCOMPARE(replaced.count(), 0);
            compareStates(stateOf(doc), before);
            return;
        }
        QVERIFY2(opened, qPrintable(c.name + ": " + error));
        QCOMPARE(replaced.count(), 1);
        QCOMPARE(doc.filePath(), c.file);
        const QStringList notes = doc.buildNotes();
        if (c.outcome == "warning") {
            QVERIFY2(!test::matchingLine(c, notes.join('\n')).isEmpty(),
                     qPrintable(c.name + ": " + notes.join('\n')));
        } else {
            QVERIFY2(notes.isEmpty(), qPrintable(notes.join('\n')));
        }
        if (!c.result.isEmpty()) QCOMPARE(clothCounts(doc), c.result);
        if (c.outcome == "export_refused") {
            // File > Export Animation with that path: refused before anything starts.
            QTemporaryDir exports;
            AnimationExportSettings settings;
            settings.path = exports.filePath(c.exportPath).toStdString();
            const std::string yaml =
                doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
            AnimationExportJob job(*registry, yaml, c.file.toStdString(), settings);
            QString refusal;
            try {
                job.start();
            } catch (const ExportError& e) {
                refusal = QString::fromUtf8(e.what());
            }
            for (const QString& expected : c.expect)
                QVERIFY2(refusal.contains(expected),
                         qPrintable(c.name + ": " + refusal + "\nexpected: " + expected));
            QCOMPARE(QDir(exports.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries),
                     QStringList{});
            return;
        }
        if (c.outcome != "run_fails") return;

        // Runs until the failure: paused, the message shown, the scene kept, Reset offered.
        const DocumentState start = stateOf(doc);
        test::ReceivedSignals<const QString&, const QString&> failed(
            &doc.controller(), &SimulationController::simulationFailed);
        doc.controller().setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(failed.count() == 1, 30000);
        QTRY_VERIFY(!doc.controller().isPlaying());
        const QString message = failed.first();
        for (const QString& expected : c.expect)
            QVERIFY2(message.contains(expected), qPrintable(message + "\nexpected: " + expected));
        const DocumentState after = stateOf(doc);
        QCOMPARE(after.filePath, start.filePath);
        QCOMPARE(after.components, start.components);
        QCOMPARE(after.yaml, start.yaml);
        QVERIFY(!after.modified);
        QVERIFY(after.steps > 0);
        doc.controller().reset();
        const DocumentState reset = stateOf(doc);
        QCOMPARE(reset.steps, std::int64_t(0));
        QVERIFY(reset.x == start.x);
        QCOMPARE(failed.count(), 1);
    }

    // A plugin force that throws at its step 3, stepped by hand: steps 0, 1 and 2 run, the
    // fourth stops with the plugin's message and leaves the cloth as step 2 left it (forces
    // run before the integrator moves anything), and the document is unchanged.
    void aPluginThatThrowsInAStepPausesAndKeepsTheScene() {
        const auto& cases = badInputCases();
        const auto found = std::find_if(cases.begin(), cases.end(), [](const BadInputCase& c) {
            return c.name == "plugin_throws_in_step";
        });
        QVERIFY(found != cases.end());
        QTemporaryDir plugins;
        QString error;
        QVERIFY2(test::fillPluginFolder(*found, plugins.path(), &error), qPrintable(error));
        const auto registry = registryFor(*found, plugins.path());
        EditorDocument doc(*registry);
        QVERIFY2(doc.open(found->file, &error), qPrintable(error));
        QSignalSpy failed(&doc.controller(), &SimulationController::simulationFailed);
        for (int k = 0; k < 3; ++k) doc.controller().stepOnce();
        QCOMPARE(failed.count(), 0);
        const DocumentState before = stateOf(doc);
        QCOMPARE(before.steps, std::int64_t(3));
        doc.controller().stepOnce();
        QCOMPARE(failed.count(), 1);
        const QString message = failed.front().front().toString();
        QVERIFY2(message.contains("step 3 (t = 0.003 s)"), qPrintable(message));
        QVERIFY2(message.contains("force fake_throwing_force threw in addForces"),
                 qPrintable(message));
        QVERIFY2(message.contains("the fake widget jammed"), qPrintable(message));
        QVERIFY(!doc.controller().isPlaying());
        compareStates(stateOf(doc), before);
        // Playing again meets the same failure at once, and pauses again.
        doc.controller().setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(failed.count() == 2, 10000);
        QTRY_VERIFY(!doc.controller().isPlaying());
        compareStates(stateOf(doc), before);
        doc.controller().reset();
        QCOMPARE(stateOf(doc).steps, std::int64_t(0));
    }
};

QTEST_MAIN(TestBadInputs)
#include "test_bad_inputs.moc"
