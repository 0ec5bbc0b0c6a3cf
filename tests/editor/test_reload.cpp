// Live reload in the editor: a rebuilt plugin's components replaced in the running scene
// (EditorDocument::reloadPlugin), the cloth going on from where it was; a refused build that
// keeps the old one running; the watcher and the Plugins window.
//
// The scene: a free 2 x 2 grid of 0.5 kg particles, semi-implicit Euler with dt = 0.01 s and
// viscosity 1, gravity switched off, fake_reloadable_force named `pusher`, and the plugin's
// holder constraint pinning vertex 0. Build 1 of the plugin pushes each particle with `gain`
// newtons along +y, build 2 with gain * boost (boost defaults to 2). So with gain = 3 N one
// step changes a free particle's vertical velocity by dt * F / m: 0.01 * 3 / 0.5 = 0.06 m/s
// with build 1, 0.01 * 6 / 0.5 = 0.12 m/s with build 2.

#include "EditorDocument.h"
#include "MainWindow.h"
#include "ParameterPanel.h"
#include "PluginWatcher.h"
#include "PluginsDialog.h"
#include "SceneTreePanel.h"
#include "TestSupport.h"

#include <QCheckBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <tuple>

using namespace weft;
using namespace weft::editor;

namespace {

std::filesystem::path reloadableBuild(int version) {
    return std::filesystem::path(WEFT_TEST_PLUGIN_DIR) / "reloadable" /
           ("weft_fake_reloadable_v" + std::to_string(version) + ".so");
}

// As a linker does: written beside the target, then renamed over it.
void replaceFile(const std::filesystem::path& from, const std::filesystem::path& target) {
    const std::filesystem::path part = target.string() + ".part";
    std::filesystem::copy_file(from, part, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::rename(part, target);
}

void replaceWithText(const std::filesystem::path& target) {
    const std::filesystem::path part = target.string() + ".part";
    std::ofstream(part) << "an interrupted link left this\n";
    std::filesystem::rename(part, target);
}

const char* kScene = "weft: 1\n"
                     "cloth:\n"
                     "  grid: {rows: 2, cols: 2, width: 1, height: 1}\n"
                     "  vertex_mass: 0.5\n"
                     "integrator: {type: semi_implicit_euler, dt: 0.01, viscosity: 1}\n"
                     "forces:\n"
                     "  - {type: gravity, g: [0, 0, 0]}\n"
                     "  - {type: fake_reloadable_force, name: pusher}\n"
                     "constraints:\n"
                     "  - {type: fake_reloadable_marker}\n"
                     "  - {type: fake_reloadable_holder, name: holder}\n";

struct State {
    std::vector<Vec3> x, v;
    std::vector<Real> invMass;
    double time = 0;
    std::int64_t steps = 0;
};

bool anyContains(const QStringList& notes, const QString& fragment) {
    return std::any_of(notes.begin(), notes.end(),
                       [&](const QString& n) { return n.contains(fragment); });
}

}  // namespace

class TestReload : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void init() {
        dir_ = std::make_unique<QTemporaryDir>();
        QVERIFY(dir_->isValid());
        plugin_ = std::filesystem::path(dir_->path().toStdString()) / "weft_fake_reloadable.so";
        std::filesystem::copy_file(reloadableBuild(1), plugin_);
        scene_ = dir_->filePath("reload.yaml");
        QFile file(scene_);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(kScene);
        file.close();
        registry_ = test::standardRegistry();
        QCOMPARE(registry_->loadFile(plugin_).status, PluginStatus::Loaded);
        document_ = std::make_unique<EditorDocument>(*registry_);
        QString error;
        QVERIFY2(document_->open(scene_, &error), qPrintable(error));
    }

    void cleanup() {
        document_.reset();
        registry_.reset();
        dir_.reset();
    }

    void aReloadSwapsTheComponentAndKeepsTheCloth() {
        EditorDocument& doc = *document_;
        // Vertex 0 released, as pins.release does: attaching a new holder would pin it again,
        // and a reload must leave it free and moving.
        Component* holder = doc.controller().locked([&] { return doc.scene().find("holder"); });
        QVERIFY(state().invMass[0] == 0);
        QVERIFY(doc.invokeAction(*holder, "release", {}));
        for (int k = 0; k < 5; ++k) doc.controller().stepOnce();
        Component* old = pusher();
        Component* gravity = doc.controller().locked([&] { return doc.scene().forces[0].get(); });
        QVERIFY(doc.setParameter(*old, "gain", 3.0));
        QVERIFY(doc.setParameter(*old, "legacy_scale", 4.0));
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.06);  // build 1

        replaceFile(reloadableBuild(2), plugin_);
        const State before = state();
        QSignalSpy changed(&doc, &EditorDocument::componentsChanged);
        QSignalSpy replaced(&doc, &EditorDocument::componentReplaced);
        const PluginReloadReport report = doc.reloadPlugin(pluginFile());
        QVERIFY2(report.loaded, qPrintable(report.message));
        QCOMPARE(report.replaced, 2);  // pusher and holder
        QVERIFY2(report.message.contains("Reloaded weft_fake_reloadable.so 2.0.0"),
                 qPrintable(report.message));

        // The reload itself changes nothing of the cloth nor of the time.
        const State after = state();
        QVERIFY(after.x == before.x);
        QVERIFY(after.v == before.v);
        QVERIFY(after.invMass == before.invMass);
        QCOMPARE(after.time, before.time);
        QCOMPARE(after.steps, before.steps);
        QVERIFY(after.invMass[0] > 0);
        QVERIFY(after.v[0].y() > 0);

        // A new instance at the same place, with the value set before; the other file's
        // component is the same object.
        Component* fresh = pusher();
        QVERIFY(fresh != old);
        QCOMPARE(doc.controller().locked([&] { return doc.scene().forces[0].get(); }), gravity);
        const auto [index, hasBoost, gain] = doc.controller().locked([&] {
            return std::tuple(doc.scene().indexOf(*fresh), fresh->params().contains("boost"),
                              fresh->params().getReal("gain"));
        });
        QCOMPARE(index, 1);
        QVERIFY(hasBoost);
        QCOMPARE(gain, 3.0);
        QCOMPARE(replaced.count(), 2);
        QCOMPARE(replaced.front().at(0).value<Component*>(), old);
        QCOMPARE(replaced.front().at(1).value<Component*>(), fresh);
        QVERIFY(changed.count() >= 1);

        // What did not carry over is reported: the parameter build 2 dropped, the one whose
        // type changed, the new one, and the constraint type build 2 no longer has.
        QVERIFY2(anyContains(report.notes, "pusher.legacy_scale: no longer a parameter"),
                 qPrintable(report.notes.join('\n')));
        QVERIFY(anyContains(report.notes, "pusher.label: was string, is now int"));
        QVERIFY(anyContains(report.notes, "pusher.boost: new parameter, default 2"));
        QVERIFY(anyContains(report.notes, "fake_reloadable_marker: the new build has no type "
                                          "fake_reloadable_marker"));
        QCOMPARE(report.notes.size(), 4);

        // The next steps run build 2.
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.12);
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.12);

        // Undo puts build 1's instance back, still holding its library and its value.
        QCOMPARE(doc.undoStack().undoText(), QString("Reload weft_fake_reloadable.so"));
        doc.undoStack().undo();
        QCOMPARE(pusher(), old);
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.06);
        doc.undoStack().undo();  // legacy_scale, on build 1's instance
        const double legacy =
            doc.controller().locked([&] { return old->params().getReal("legacy_scale"); });
        QCOMPARE(legacy, 1.0);
        doc.undoStack().redo();
        doc.undoStack().redo();
        QCOMPARE(pusher(), fresh);
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.12);
    }

    void aReloadWhileRunningKeepsRunning() {
        EditorDocument& doc = *document_;
        doc.controller().setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(doc.controller().frame().steps > 5, 5000);
        replaceFile(reloadableBuild(2), plugin_);
        const PluginReloadReport report = doc.reloadPlugin(pluginFile());
        QVERIFY2(report.loaded, qPrintable(report.message));
        const std::int64_t at = doc.controller().frame().steps;
        QTRY_VERIFY_WITH_TIMEOUT(doc.controller().frame().steps > at + 5, 5000);
        doc.controller().setPlaying(false);
        Component* fresh = pusher();
        QVERIFY(doc.controller().locked([&] { return fresh->params().contains("boost"); }));
    }

    void aRefusedRebuildKeepsTheOldBuildRunning() {
        EditorDocument& doc = *document_;
        Component* old = pusher();
        QVERIFY(doc.setParameter(*old, "gain", 3.0));
        const int commands = doc.undoStack().count();
        const QString file = QString::fromStdString(plugin_.string());

        replaceWithText(plugin_);
        PluginReloadReport report = doc.reloadPlugin(file);
        QVERIFY(!report.loaded);
        QVERIFY2(report.message.contains("Cannot reload weft_fake_reloadable.so: load error:"),
                 qPrintable(report.message));
        QVERIFY2(report.message.contains(file), qPrintable(report.message));
        QVERIFY(report.message.contains("The running build stays in use."));
        QCOMPARE(report.replaced, 0);

        replaceFile(std::filesystem::path(WEFT_TEST_PLUGIN_DIR) / "weft_fake_wrong_abi.so",
                    plugin_);
        report = doc.reloadPlugin(file);
        QVERIFY(!report.loaded);
        QVERIFY2(report.message.contains("ABI mismatch: plugin ABI version 43"),
                 qPrintable(report.message));

        QCOMPARE(pusher(), old);
        QCOMPARE(doc.undoStack().count(), commands);
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.06);  // still build 1
        QVERIFY(!registry_->create("fake_reloadable_force")->params().contains("boost"));
    }

    void theWatcherReloadsWhenABuildReplacesTheFile() {
        EditorDocument& doc = *document_;
        QVERIFY(doc.setParameter(*pusher(), "gain", 3.0));
        PluginWatcher watcher(doc);
        const QString file = QString::fromStdString(plugin_.string());
        watcher.setWatched(file, true);
        QVERIFY(watcher.isWatched(file));
        QSignalSpy reloaded(&watcher, &PluginWatcher::reloaded);

        // Another file of the folder changing is no rebuild.
        QFile other(dir_->filePath("notes.txt"));
        QVERIFY(other.open(QIODevice::WriteOnly));
        other.write("unrelated\n");
        other.close();
        QTest::qWait(3 * PluginWatcher::kSettleMs);
        QCOMPARE(reloaded.count(), 0);

        replaceFile(reloadableBuild(2), plugin_);
        QTRY_COMPARE_WITH_TIMEOUT(reloaded.count(), 1, 5000);
        PluginReloadReport report = reloaded.at(0).at(1).value<PluginReloadReport>();
        QCOMPARE(reloaded.at(0).at(0).toString(), file);
        QVERIFY2(report.loaded, qPrintable(report.message));
        QCOMPARE(report.replaced, 2);
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.12);

        // The replaced file is watched again: the next build, a broken one, is seen too, and
        // refused with the reason; build 2 goes on.
        replaceWithText(plugin_);
        QTRY_COMPARE_WITH_TIMEOUT(reloaded.count(), 2, 5000);
        report = reloaded.at(1).at(1).value<PluginReloadReport>();
        QVERIFY(!report.loaded);
        QVERIFY2(report.message.contains("load error"), qPrintable(report.message));
        QCOMPARE(verticalVelocityChangeOfOneStep(), 0.12);

        watcher.setWatched(file, false);
        QVERIFY(watcher.watchedFiles().isEmpty());
        replaceFile(reloadableBuild(1), plugin_);
        QTest::qWait(3 * PluginWatcher::kSettleMs);
        QCOMPARE(reloaded.count(), 2);
    }

    void thePluginsWindowReloadsTheSelectedFile() {
        EditorDocument& doc = *document_;
        PluginWatcher watcher(doc);
        PluginsDialog dialog(doc, watcher);
        const QString file = QString::fromStdString(plugin_.string());
        QVERIFY(!dialog.reloadButton()->isEnabled());  // nothing selected
        int row = -1;
        QTableWidget& table = *dialog.filesTable();
        for (int r = 0; r < table.rowCount(); ++r)
            if (table.item(r, PluginsDialog::FileColumn)->text() == "weft_fake_reloadable.so")
                row = r;
        QVERIFY(row >= 0);
        dialog.filesTable()->selectRow(row);
        QCOMPARE(dialog.selectedFile(), file);
        QVERIFY(dialog.reloadButton()->isEnabled());

        QSignalSpy reloaded(&dialog, &PluginsDialog::pluginReloaded);
        replaceFile(reloadableBuild(2), plugin_);
        dialog.reloadButton()->click();
        QCOMPARE(reloaded.count(), 1);
        const QLabel& status = *dialog.reloadStatusLabel();
        QVERIFY2(status.text().startsWith("Reloaded weft_fake_reloadable.so 2.0.0"),
                 qPrintable(status.text()));
        QVERIFY(status.text().contains("pusher.legacy_scale"));
        QCOMPARE(table.item(row, PluginsDialog::VersionColumn)->text(), QString("2.0.0"));
        QCOMPARE(dialog.selectedFile(), file);

        replaceWithText(plugin_);
        dialog.reloadButton()->click();
        QCOMPARE(reloaded.count(), 2);
        QVERIFY2(status.text().startsWith("Cannot reload weft_fake_reloadable.so"),
                 qPrintable(status.text()));
        QVERIFY(status.styleSheet().contains("color"));
        // The table still shows the build that runs.
        QCOMPARE(table.item(row, PluginsDialog::StatusColumn)->text(), QString("loaded"));
        QCOMPARE(table.item(row, PluginsDialog::VersionColumn)->text(), QString("2.0.0"));

        dialog.watchCheckBox()->setChecked(true);
        QVERIFY(watcher.isWatched(file));
        dialog.watchCheckBox()->setChecked(false);
        QVERIFY(!watcher.isWatched(file));
    }

    void theWindowKeepsTheReloadedComponentSelected() {
        // Never shown: the viewport needs no OpenGL context for this.
        MainWindow window(*registry_);
        QVERIFY(window.openFile(scene_, true));
        auto* tree = window.findChild<SceneTreePanel*>();
        auto* panel = window.findChild<ParameterPanel*>();
        QVERIFY(tree && panel);
        EditorDocument& doc = window.document();
        Component* old = doc.controller().locked([&] { return doc.scene().find("pusher"); });
        tree->selectComponent(old);
        QCOMPARE(panel->component(), old);

        replaceFile(reloadableBuild(2), plugin_);
        QVERIFY(doc.reloadPlugin(pluginFile()).loaded);
        Component* fresh = doc.controller().locked([&] { return doc.scene().find("pusher"); });
        QVERIFY(fresh != old);
        QCOMPARE(tree->selectedComponent(), fresh);
        QCOMPARE(panel->component(), fresh);
        doc.undoStack().undo();
        QCOMPARE(tree->selectedComponent(), old);
        QCOMPARE(panel->component(), old);
    }

private:
    QString pluginFile() const { return QString::fromStdString(plugin_.string()); }

    Component* pusher() {
        return document_->controller().locked([&] { return document_->scene().find("pusher"); });
    }

    State state() {
        return document_->controller().locked([&] {
            const Simulation& simulation = document_->controller().simulation();
            const Cloth& cloth = simulation.cloth();
            return State{cloth.x, cloth.v, cloth.invMass, simulation.time(), simulation.steps()};
        });
    }

    // The change of particle 3's vertical velocity over one step (free whatever the holder
    // does), to 1e-5 m/s: float arithmetic on velocities of a few m/s.
    double verticalVelocityChangeOfOneStep() {
        const double before = state().v[3].y();
        document_->controller().stepOnce();
        const double change = state().v[3].y() - before;
        return std::round(change * 1e5) / 1e5;
    }

    std::unique_ptr<QTemporaryDir> dir_;
    std::filesystem::path plugin_;
    QString scene_;
    std::unique_ptr<Registry> registry_;
    std::unique_ptr<EditorDocument> document_;
};

QTEST_MAIN(TestReload)
#include "test_reload.moc"
