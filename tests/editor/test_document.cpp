// The editor's document without any window: files (open, save, a bad file keeps the current
// scene), undoable edits (parameters, components, pins) and the simulation thread.

#include "ChildProcess.h"
#include "EditorDocument.h"
#include "ReceivedSignals.h"
#include "TestSupport.h"

#include <weft/Pinning.h>
#include <weft/Roles.h>
#include <weft/SceneIO.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>

using namespace weft;
using namespace weft::editor;

namespace {

QString dataScene(const char* name) {
    return QString::fromStdString(test::dataPath(std::string("scenes/") + name));
}

QString readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

Component* findComponent(EditorDocument& doc, const std::string& name) {
    return doc.controller().locked([&] { return doc.scene().find(name); });
}

}  // namespace

class TestDocument : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void opensAndSavesTheSameScene() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(dataScene("cli_small.yaml"), &error), qPrintable(error));
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.displayName(), QString("cli_small.yaml"));
        QTemporaryDir dir;
        const QString copy = dir.filePath("copy.yaml");
        QVERIFY2(doc.saveAs(copy, &error), qPrintable(error));
        QCOMPARE(doc.filePath(), copy);
        // Reopened, the copy describes the same scene: saving it again gives the same text.
        EditorDocument again(test::plugins());
        QVERIFY2(again.open(copy, &error), qPrintable(error));
        const QString second = dir.filePath("second.yaml");
        QVERIFY(again.saveAs(second, &error));
        QCOMPARE(readAll(second), readAll(copy));
        const std::string original =
            doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
        QCOMPARE(readAll(copy).toStdString(), original);
    }

    void aBadSceneLeavesTheCurrentOneInPlace() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        Scene* before = &doc.scene();
        QSignalSpy replaced(&doc, &EditorDocument::sceneReplaced);
        QVERIFY(!doc.open(dataScene("cli_bad.yaml"), &error));
        QVERIFY2(error.contains("cli_bad.yaml:5:"), qPrintable(error));
        QVERIFY(!doc.open("no/such/file.yaml", &error));
        QVERIFY(!error.isEmpty());
        QCOMPARE(&doc.scene(), before);
        QCOMPARE(replaced.count(), 0);
        QVERIFY(doc.filePath().endsWith("cli_small.yaml"));
        QCOMPARE(doc.controller().frame().positions.size(), std::size_t(30));
    }

    void aFailedSaveKeepsTheOldFileAndTheEdits() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        Component* gravity = findComponent(doc, "gravity");
        QVERIFY(doc.setParameter(*gravity, "g", Vec3d(0, -1, 0)));
        QVERIFY(doc.isModified());
        QVERIFY(!doc.saveAs("/no/such/folder/scene.yaml", &error));
        QVERIFY2(error.contains("scene.yaml"), qPrintable(error));
        QVERIFY(doc.isModified());
        QVERIFY(doc.filePath().endsWith("cli_small.yaml"));
    }

    // The same, where the failure is real: a read-only folder (the suite runs as root, so the
    // save runs in a child that drops to uid 65534) and a full disk (a file size limit below
    // the scene's size). The old file stays whole, nothing is left beside it, and the document
    // keeps its edits, its file and its modified state. The checks run in the child, on the
    // document as the fork left it; the files are checked here.
    void aSaveThatFailsForRealKeepsTheOldFileAndTheEdits_data() {
        QTest::addColumn<bool>("readOnly");
        QTest::newRow("read-only folder") << true;
        QTest::newRow("full disk") << false;
    }
    void aSaveThatFailsForRealKeepsTheOldFileAndTheEdits() {
        QFETCH(bool, readOnly);
        QTemporaryDir dir;
        QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                              QFile::ReadOther | QFile::ExeOther);
        QVERIFY(QDir(dir.path()).mkdir("scenes"));
        const QString folder = dir.filePath("scenes");
        const QString path = folder + "/curtain.yaml";
        QVERIFY(QFile::copy(dataScene("cli_small.yaml"), path));
        const QString old = readAll(path);
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(path, &error), qPrintable(error));
        Component* gravity = findComponent(doc, "gravity");
        QVERIFY(doc.setParameter(*gravity, "g", Vec3d(0, -1, 0)));
        QVERIFY(doc.isModified());
        const std::string edited =
            doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
        QVERIFY(edited.size() > 512);

        test::ChildLimits limits;
        if (readOnly) {
            QFile::setPermissions(folder, QFile::ReadOwner | QFile::ExeOwner | QFile::ReadOther |
                                              QFile::ExeOther);
            limits.unprivileged = true;
        } else {
            limits.fileSizeLimit = 512;  // bytes: the edited scene does not fit
        }
        const char* reason = readOnly ? "Permission denied" : "File too large";
        const test::ChildResult child = test::runInChild(limits, [&]() -> std::string {
            QString why;
            if (doc.save(&why)) return "the save succeeded";
            if (!why.contains(path) || !why.contains(reason))
                return "unclear: " + why.toStdString();
            if (!doc.isModified()) return "the document no longer counts as modified";
            if (doc.filePath() != path) return "the document changed its file";
            const std::string now =
                doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
            if (now != edited) return "the edits are gone";
            return {};
        });
        QFile::setPermissions(folder, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        QVERIFY2(child.exited && child.report.empty(), child.report.c_str());
        QCOMPARE(readAll(path), old);
        QCOMPARE(QDir(folder).entryList(QDir::Files | QDir::Hidden), QStringList{"curtain.yaml"});
        // Here, where the folder can be written, the same document saves its edits.
        QVERIFY2(doc.save(&error), qPrintable(error));
        QVERIFY(!doc.isModified());
        QCOMPARE(readAll(path).toStdString(), edited);
    }

    void parameterEditsUndoAndRedo() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        Component* integrator = findComponent(doc, "integrator");
        auto dt = [&] {
            return doc.controller().locked([&] { return integrator->params().getReal("dt"); });
        };
        QCOMPARE(dt(), 0.001);
        QVERIFY(doc.setParameter(*integrator, "dt", 0.0005));
        QVERIFY(doc.setParameter(*integrator, "dt", 0.0002));  // merges with the previous edit
        QCOMPARE(dt(), 0.0002);
        QCOMPARE(doc.undoStack().count(), 1);
        doc.undoStack().undo();
        QCOMPARE(dt(), 0.001);
        QVERIFY(!doc.isModified());
        doc.undoStack().redo();
        QCOMPARE(dt(), 0.0002);
        // Refused by the range: nothing changes, nothing is pushed.
        QVERIFY(!doc.setParameter(*integrator, "dt", -1.0, &error));
        QVERIFY2(error.contains("out of range"), qPrintable(error));
        QCOMPARE(dt(), 0.0002);
        QCOMPARE(doc.undoStack().count(), 1);
    }

    void aValueTheClothRefusesIsRolledBack() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        Component* pins = findComponent(doc, "pins");
        QVERIFY(!doc.setParameter(*pins, "vertices", IntList{0, 300}, &error));
        QVERIFY2(error.contains("300"), qPrintable(error));
        const IntList kept =
            doc.controller().locked([&] { return pins->params().getIntList("vertices"); });
        QCOMPARE(kept, (IntList{0, 4}));
        QCOMPARE(doc.undoStack().count(), 0);
    }

    // A solid moved in the panel is put at its new place, not swept there through the cloth
    // (the next substep would otherwise take the jump for the solid's motion and carry the
    // cloth along its path).
    void aSolidMovedInThePanelJumpsWithoutSweepingTheCloth() {
        QTemporaryDir dir;
        const QString path = dir.filePath("jump.yaml");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("weft: 1\n"
                   "cloth:\n"
                   "  grid: {rows: 11, cols: 11, width: 1.0, height: 1.0, origin: [-0.5, 0, -0.5], "
                   "plane: xz}\n"
                   "integrator: {type: semi_implicit_euler, dt: 0.001}\n"
                   "forces: [{type: springs}]\n"
                   "colliders: [{type: sphere, center: [0, -1, 0], radius: 0.5}]\n");
        file.close();
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(path, &error), qPrintable(error));
        SimulationController& controller = doc.controller();
        controller.stepOnce();
        Component* sphere = findComponent(doc, "sphere");
        // From below the cloth to above it: the path crosses the cloth, the new place does not.
        QVERIFY2(doc.setParameter(*sphere, "center", Vec3d(0, 1, 0), &error), qPrintable(error));
        controller.stepOnce();
        controller.locked([&] {
            for (const Vec3& x : controller.simulation().cloth().x) QVERIFY(std::abs(x.y()) < 1e-6);
        });
    }

    void componentsAddRemoveMoveEnableWithUndo() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        auto forceNames = [&] {
            return doc.controller().locked([&] {
                QStringList names;
                for (const auto& f : doc.scene().forces) names << QString::fromStdString(f->name());
                return names;
            });
        };
        QCOMPARE(forceNames(), (QStringList{"springs", "gravity"}));
        Component* wind = doc.addComponent("wind", &error);
        QVERIFY2(wind, qPrintable(error));
        Component* second = doc.addComponent("gravity", &error);
        QVERIFY(second);
        QCOMPARE(forceNames(), (QStringList{"springs", "gravity", "wind", "gravity_2"}));
        doc.moveComponent(*wind, -2);
        QCOMPARE(forceNames(), (QStringList{"wind", "springs", "gravity", "gravity_2"}));
        doc.setEnabled(*wind, false);
        QVERIFY(!doc.controller().locked([&] { return wind->enabled(); }));
        Component* gravity = findComponent(doc, "gravity");
        doc.removeComponent(*gravity);
        QCOMPARE(forceNames(), (QStringList{"wind", "springs", "gravity_2"}));
        QVERIFY(!doc.addComponent("no_such_type", &error));
        QVERIFY2(error.contains("unknown component type"), qPrintable(error));

        doc.undoStack().undo();  // remove
        QCOMPARE(forceNames(), (QStringList{"wind", "springs", "gravity", "gravity_2"}));
        doc.undoStack().undo();  // disable
        QVERIFY(doc.controller().locked([&] { return wind->enabled(); }));
        doc.undoStack().undo();  // move
        doc.undoStack().undo();  // add gravity_2
        doc.undoStack().undo();  // add wind
        QCOMPARE(forceNames(), (QStringList{"springs", "gravity"}));
        QVERIFY(!doc.isModified());
        doc.undoStack().redo();
        QCOMPARE(forceNames(), (QStringList{"springs", "gravity", "wind"}));
    }

    void replacingTheIntegratorIsUndoable() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        QVERIFY(doc.addComponent("explicit_euler", &error));
        auto type = [&] {
            return doc.controller().locked([&] { return doc.scene().integrator->type(); });
        };
        QCOMPARE(type(), std::string("explicit_euler"));
        doc.undoStack().undo();
        QCOMPARE(type(), std::string("semi_implicit_euler"));
        Component* integrator = findComponent(doc, "integrator");
        doc.removeComponent(*integrator);  // refused: a scene always has an integrator
        QCOMPARE(type(), std::string("semi_implicit_euler"));
    }

    // Found by the monkey (editor.render_monkey): the pins of the default scene removed, the
    // scene saved, and the file refused because its event still named them.
    void removingAComponentTakesItsEventsAlong() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(QString::fromStdString(test::scenePath("default.yaml")), &error),
                 qPrintable(error));
        auto yaml = [&] {
            return doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
        };
        const std::string loaded = yaml();
        QVERIFY(loaded.find("do: pins.release") != std::string::npos);
        doc.removeComponent(*findComponent(doc, "pins"));
        QVERIFY(yaml().find("pins.release") == std::string::npos);
        QTemporaryDir dir;
        const QString saved = dir.filePath("without_pins.yaml");
        QVERIFY2(doc.saveAs(saved, &error), qPrintable(error));
        EditorDocument again(test::plugins());
        QVERIFY2(again.open(saved, &error), qPrintable(error));
        doc.undoStack().undo();
        QCOMPARE(yaml(), loaded);  // the pins and their event, at its place
        doc.undoStack().redo();
        QVERIFY(yaml().find("pins.release") == std::string::npos);
    }

    // Found by the monkey: the table preset saved elsewhere named its collider's mesh relative
    // to the preset's folder, and did not open again.
    void savingElsewhereKeepsTheComponentsFiles() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.newFromPreset(QString::fromStdString(test::scenePath("table.yaml")), &error),
                 qPrintable(error));
        QTemporaryDir dir;
        const QString saved = dir.filePath("elsewhere/table.yaml");
        QVERIFY(QDir().mkpath(QFileInfo(saved).path()));
        QVERIFY2(doc.saveAs(saved, &error), qPrintable(error));
        EditorDocument again(test::plugins());
        QVERIFY2(again.open(saved, &error), qPrintable(error));
        Component* table = findComponent(again, "table");
        QVERIFY(table);
        const std::string file =
            again.controller().locked([&] { return table->params().getString("file"); });
        QVERIFY2(std::filesystem::equivalent(QFileInfo(saved).path().toStdString() + "/" + file,
                                             test::scenePath("meshes/table.obj")),
                 file.c_str());
    }

    // An edit made before a save elsewhere, undone after it: its relative paths name the same
    // files from the new folder (the cloth's mesh built again, the collider's mesh found).
    void undoAfterSavingElsewhereKeepsThePaths() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.newFromPreset(QString::fromStdString(test::scenePath("table.yaml")), &error),
                 qPrintable(error));
        Component* table = findComponent(doc, "table");
        QVERIFY2(doc.setParameter(*table, "file", std::string("meshes/pole.obj"), &error),
                 qPrintable(error));
        ClothSpec cloth = doc.cloth();
        cloth.mesh = "meshes/pillow.obj";
        cloth.grid.reset();
        QVERIFY2(doc.setCloth(cloth, &error), qPrintable(error));
        QTemporaryDir dir;
        const QString saved = dir.filePath("elsewhere/table.yaml");
        QVERIFY(QDir().mkpath(QFileInfo(saved).path()));
        QVERIFY2(doc.saveAs(saved, &error), qPrintable(error));
        QSignalSpy refused(&doc, &EditorDocument::clothRefused);
        doc.undoStack().undo();  // the grid again
        doc.undoStack().redo();  // the pillow's mesh, from the new folder
        QCOMPARE(refused.count(), 0);
        const std::filesystem::path folder = QFileInfo(saved).path().toStdString();
        QVERIFY(std::filesystem::equivalent(folder / doc.cloth().mesh,
                                            test::scenePath("meshes/pillow.obj")));
        doc.undoStack().undo();
        doc.undoStack().undo();  // the table's own mesh
        const std::string file =
            doc.controller().locked([&] { return table->params().getString("file"); });
        QVERIFY2(std::filesystem::equivalent(folder / file, test::scenePath("meshes/table.obj")),
                 file.c_str());
    }

    // Found by the monkey: pins.pin run from the panel added its vertex to the scene's pins,
    // outside the undo history, and a redo after an undo lost it.
    void whatAnActionChangesOfTheSceneIsUndoable() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        Component* pins = findComponent(doc, "pins");
        auto vertices = [&] {
            return doc.controller().locked([&] { return pins->params().getIntList("vertices"); });
        };
        auto pinned = [&](Index v) {
            return doc.controller().locked([&] {
                return doc.controller().simulation().cloth().isPinned(v);
            });
        };
        const IntList loaded = vertices();
        QVERIFY2(doc.invokeAction(*pins, "pin", {{"vertex", std::int64_t(7)}}, &error),
                 qPrintable(error));
        QVERIFY(vertices() != loaded);
        QVERIFY(pinned(7));
        QCOMPARE(doc.undoStack().count(), 1);
        doc.undoStack().undo();
        QCOMPARE(vertices(), loaded);
        QVERIFY(!pinned(7));
        doc.undoStack().redo();
        QVERIFY(vertices() != loaded);
        QVERIFY(pinned(7));
        // An action that changes no parameter leaves the history as it is.
        QVERIFY(doc.invokeAction(*pins, "release", {}, &error));
        QCOMPARE(doc.undoStack().count(), 1);
    }

    void pinningThroughThePinsConstraint() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        auto pinned = [&](Index p) {
            return doc.controller().locked([&] {
                return doc.controller().simulation().cloth().isPinned(p);
            });
        };
        QVERIFY(pinned(0) && pinned(4) && !pinned(2));
        QVERIFY2(doc.setVertexPinned(2, true, &error), qPrintable(error));
        QVERIFY(pinned(2));
        QVERIFY(doc.setVertexPinned(0, false, &error));
        QVERIFY(!pinned(0));
        doc.undoStack().undo();
        QVERIFY(pinned(0));
        doc.undoStack().undo();
        QVERIFY(!pinned(2));
    }

    // Undone pin edits give the scene loaded exactly: after Release Pins (which frees the
    // vertices but keeps the scene's list, so that the undone pins hold nothing), and for
    // an unpin of the list's first vertex (which a pin would put back at its end).
    void undoingPinEditsGivesTheSceneLoaded() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        const auto yaml = [&] {
            return doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
        };
        const std::string loaded = yaml();
        QVERIFY2(loaded.find("vertices: [0, 4]") != std::string::npos, loaded.c_str());
        QVERIFY2(doc.setVertexPinned(0, false, &error), qPrintable(error));
        QVERIFY2(doc.setVertexPinned(2, true, &error), qPrintable(error));
        QVERIFY2(doc.setVertexPinned(7, true, &error), qPrintable(error));
        const std::vector<WithRole<Pinning>> pins = doc.pinningComponents();
        QCOMPARE(pins.size(), std::size_t(1));
        QVERIFY(doc.editPins(
            *pins.front().component,
            [](Pinning& role, Cloth& cloth, double) { role.release(cloth); }, &error));
        QCOMPARE(doc.undoStack().count(), 3);
        doc.undoStack().setIndex(0);
        QCOMPARE(yaml(), loaded);
        doc.undoStack().setIndex(3);
        const std::string edited = yaml();
        QVERIFY2(edited.find("vertices: [4, 2, 7]") != std::string::npos, edited.c_str());
        QVERIFY(doc.controller().locked([&] {
            return doc.controller().simulation().cloth().isPinned(7);
        }));
        doc.undoStack().setIndex(0);
        QCOMPARE(yaml(), loaded);
    }

    void pinningWithoutAPinsConstraintAddsOne() {
        QTemporaryDir dir;
        const QString path = dir.filePath("free.yaml");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(
            "weft: 1\ncloth:\n  grid: {rows: 3, cols: 3, width: 1, height: 1}\n"
            "integrator: {type: semi_implicit_euler, dt: 0.001}\nforces:\n  - {type: gravity}\n");
        file.close();
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(path, &error), qPrintable(error));
        QVERIFY2(doc.setVertexPinned(4, true, &error), qPrintable(error));
        QCOMPARE(doc.controller().locked([&] { return doc.scene().constraints.size(); }),
                 std::size_t(1));
        QCOMPARE(doc.undoStack().count(), 1);  // one macro: add the constraint, pin
        doc.undoStack().undo();
        QCOMPARE(doc.controller().locked([&] { return doc.scene().constraints.size(); }),
                 std::size_t(0));
    }

    // A cloth edit of tens of millions of vertices (a typed column count) would hold the
    // window for minutes while it is built: refused at once, the scene unchanged.
    void aClothTooLargeToEditIsRefusedAtOnce() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(dataScene("cli_small.yaml"), &error), qPrintable(error));
        const ClothSpec before = doc.cloth();
        const std::string yaml = doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
        ClothSpec huge = before;
        GridSpec grid = huge.grid.value_or(GridSpec{});
        grid.rows = 32;
        grid.cols = 2000000;
        huge.grid = grid;
        huge.mesh.clear();
        QElapsedTimer clock;
        clock.start();
        QVERIFY(!doc.setCloth(huge, &error));
        QVERIFY2(clock.elapsed() < 5000, "the refusal built the cloth first");
        QVERIFY2(error.contains("32 x 2000000 = 64000000 vertices") &&
                     error.contains("at most 1048576"),
                 qPrintable(error));
        QCOMPARE(doc.undoStack().count(), 0);
        QCOMPARE(doc.controller().locked([&] { return sceneToYaml(doc.scene()); }), yaml);
    }

    void theSimulationRunsOnItsThreadAndSteps() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        SimulationController& controller = doc.controller();
        controller.stepOnce();
        QCOMPARE(controller.frame().steps, std::int64_t(1));
        test::ReceivedSignals<> frames(&controller, &SimulationController::frameReady);
        controller.setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(controller.frame().time > 0.1, 5000);
        controller.setPlaying(false);
        QVERIFY(frames.count() > 0);
        // Paused: time stands still.
        QTest::qWait(50);
        const double paused = controller.frame().time;
        QTest::qWait(100);
        QCOMPARE(controller.frame().time, paused);
        controller.reset();
        QCOMPARE(controller.frame().time, 0.0);
        QCOMPARE(controller.frame().steps, std::int64_t(0));
    }

    void theInterfaceIsServedWhileTheSimulationRunsBehind_data() {
        QTest::addColumn<QString>("scene");
        QTest::newRow("steps shorter than a frame") << "editor_large.yaml";
        QTest::newRow("steps longer than a frame") << "editor_slow_steps.yaml";
    }

    void theInterfaceIsServedWhileTheSimulationRunsBehind() {
        QFETCH(QString, scene);
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(dataScene(qPrintable(scene)), &error), qPrintable(error));
        SimulationController& controller = doc.controller();
        QElapsedTimer clock;
        clock.start();
        controller.stepOnce();
        const qint64 step = clock.elapsed();
        controller.setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(controller.frame().steps > 4, 30000);
        // The worker lets go between two steps as soon as someone waits: each access waits
        // at most a step or so, never a whole batch after batch.
        // The bound is loose so that a loaded machine does not fail it; a worker that never
        // yields keeps the lock for seconds (under the sanitizers, where each batch is slower
        // than a frame, the timeline's plain lock in cursor() once waited for minutes).
        const std::vector<std::pair<const char*, std::function<void()>>> accesses = {
            {"locked", [&] { controller.locked([] {}); }},
            {"cursor", [&] { (void)controller.cursor(); }},
            {"hasScene", [&] { (void)controller.hasScene(); }},
            {"draggedParticle", [&] { (void)controller.draggedParticle(); }},
            {"dragSpring", [&] { (void)controller.dragSpring(); }},
        };
        const qint64 bound = 500 + 2 * step;
        for (const auto& [name, access] : accesses) {
            qint64 worst = 0;
            for (int k = 0; k < 10; ++k) {
                clock.start();
                access();
                worst = std::max(worst, clock.elapsed());
                QTest::qWait(5);
            }
            QVERIFY2(worst < bound, qPrintable(QString("%1 waited %2 ms, a step takes %3 ms")
                                                   .arg(name)
                                                   .arg(worst)
                                                   .arg(step)));
        }
        controller.setPlaying(false);
    }

    // The message names the step and a particle; the scene stays as it was (components,
    // file, not modified) and Reset gives back the initial cloth.
    void aDivergingSimulationPausesAndReports() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_explodes.yaml"), &error));
        const std::vector<Vec3> initial = doc.controller().frame().positions;
        const std::string text = doc.controller().locked([&] { return sceneToYaml(doc.scene()); });
        test::ReceivedSignals<const QString&, const QString&> failed(
            &doc.controller(), &SimulationController::simulationFailed);
        doc.controller().setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(failed.count() == 1, 10000);
        QTRY_VERIFY(!doc.controller().isPlaying());
        const QString message = failed.first();
        QVERIFY2(message.contains("non-finite"), qPrintable(message));
        QVERIFY2(message.contains(QRegularExpression("^step \\d+ \\(t = [^ ]+ s\\): ")),
                 qPrintable(message));
        QVERIFY2(message.contains(QRegularExpression("particle \\d+")), qPrintable(message));
        QVERIFY(!doc.isModified());
        QVERIFY(doc.filePath().endsWith("cli_explodes.yaml"));
        QCOMPARE(doc.controller().locked([&] { return sceneToYaml(doc.scene()); }), text);
        doc.controller().reset();
        QCOMPARE(doc.controller().frame().steps, std::int64_t(0));
        QVERIFY(doc.controller().frame().positions == initial);
    }

    // The editor answers a failed step with a dialog, whose event loop runs the timeline's
    // and the plots' timers, which ask the controller for its cursor: a single step's failure
    // is signalled with the controller free. Asked from another thread within the slot, so
    // that a controller still locked fails the test in two seconds rather than hanging it.
    void aFailedSingleStepIsSignalledWithTheControllerFree() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_explodes.yaml"), &error));
        SimulationController& controller = doc.controller();
        int failures = 0;
        bool answered = false;
        QObject::connect(&controller, &SimulationController::simulationFailed, &controller,
                         [&] {
                             ++failures;
                             auto done = std::make_shared<std::atomic<bool>>(false);
                             std::thread([&controller, done] {
                                 controller.cursor();
                                 done->store(true);
                             }).detach();
                             QElapsedTimer waited;
                             waited.start();
                             while (!done->load() && waited.elapsed() < 2000)
                                 std::this_thread::sleep_for(std::chrono::milliseconds(1));
                             answered = done->load();
                         });
        for (int k = 0; k < 100000 && failures == 0; ++k) controller.stepOnce();
        QCOMPARE(failures, 1);
        QVERIFY2(answered, "the controller was still locked when the failure was signalled");
    }

    void draggingPullsAParticleAndLetsItGo() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(dataScene("cli_small.yaml"), &error));
        SimulationController& controller = doc.controller();
        const Vec3 target(0.3f, 0.2f, 0.1f);
        const float before = (controller.frame().positions[12] - target).norm();
        DragSpringSettings strong;  // well beyond the 200 N/m springs of this 0.1 kg cloth
        strong.maxForce = 20;
        controller.setDragSpring(strong);
        controller.beginDrag(12);
        controller.dragTo(target);
        // Pulled by the drag spring (DragSpring.h), not held: it stays free while it comes.
        for (int k = 0; k < 300; ++k) controller.stepOnce();
        QVERIFY(controller.locked([&] { return !controller.simulation().cloth().isPinned(12); }));
        QVERIFY((controller.frame().positions[12] - target).norm() < before / 2);
        controller.endDrag();
        const bool free =
            controller.locked([&] { return !controller.simulation().cloth().isPinned(12); });
        QVERIFY(free);
    }
};

QTEST_MAIN(TestDocument)
#include "test_document.moc"
