// The editor's window as a new user meets it (under xvfb-run: the viewport needs OpenGL):
// the default scene keeps its cloth in view after the pins let go, shortcuts work after
// typing in a field, a click that takes the focus grabs nothing, Add offers every kind, File
// > New, Export Frame as OBJ, Screenshot, Record Video, the heat map's legend, the presets'
// descriptions and the loader's notes.
//
// Setting WEFT_RENDER_DUMP_DIR saves the grabbed images there, to look at.

#include "DragSpringDialog.h"
#include "EditorDocument.h"
#include "GLDriverResidency.h"
#include "HeatMapLegend.h"
#include "LoaderNotes.h"
#include "MainWindow.h"
#include "ParameterEditors.h"
#include "ParameterPanel.h"
#include "SceneTreeModel.h"
#include "SceneTreePanel.h"
#include "ShortcutsDialog.h"
#include "TestSupport.h"
#include "VideoRecorder.h"
#include "Viewport.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QProcess>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeView>
#include <QtTest>

using namespace weft;
using namespace weft::editor;

namespace {

QString preset(const char* name) { return MainWindow::presetDirectory() + "/" + name; }

void dump(const QImage& image, const char* name) {
    const QString dir = qEnvironmentVariable("WEFT_RENDER_DUMP_DIR");
    if (!dir.isEmpty()) image.save(QDir(dir).filePath(QString(name) + ".png"));
}

// Pixels of the cloth's warm colour (its shades under the lights): red well above green and
// blue. The background, the ground and the sphere are grey and blue.
int clothPixels(const QImage& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() > c.green() + 40 && c.red() > c.blue() + 40) ++count;
        }
    return count;
}

void send(QWidget& widget, QEvent::Type type, const QPointF& position, Qt::MouseButton button,
          Qt::MouseButtons buttons) {
    QMouseEvent event(type, position, widget.mapToGlobal(position), button, buttons,
                      Qt::NoModifier);
    QCoreApplication::sendEvent(&widget, &event);
}

struct Window {
    MainWindow window{test::plugins()};
    bool open(const QString& scene) {
        window.resize(1280, 800);
        window.show();
        window.activateWindow();
        if (!QTest::qWaitForWindowActive(&window)) return false;
        return window.newFromPreset(scene, true);
    }
    SceneTreePanel* tree() { return window.findChild<SceneTreePanel*>(); }
    ParameterPanel* panel() { return window.findChild<ParameterPanel*>(); }
    QAction* action(const QString& objectName) { return window.findChild<QAction*>(objectName); }
    Component* component(const std::string& name) {
        return window.document().controller().locked([&] {
            return window.document().scene().find(name);
        });
    }
};

}  // namespace

class TestWindowFeatures : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void cleanupTestCase() { test::keepGLDriverLoaded(); }

    void theDefaultSceneKeepsItsClothInViewAt4s() {
        Window w;
        QVERIFY(w.open(preset("default.yaml")));
        SimulationController& controller = w.window.document().controller();
        QTest::qWait(200);  // the first paint frames the scene
        while (controller.frame().time < 4.0 - 1e-9) controller.stepOnce();
        w.window.viewport().update();
        QTest::qWait(100);
        const QImage image = w.window.viewport().grabFramebuffer();
        dump(image, "default-at-4s");
        const int cloth = clothPixels(image);
        // The curtain has fallen onto the sphere, some 4 m below where it hung: still in view,
        // a sizeable part of the picture.
        QVERIFY2(cloth > image.width() * image.height() / 200,
                 qPrintable(QString("%1 cloth pixels of %2")
                                .arg(cloth)
                                .arg(image.width() * image.height())));
    }

    void shortcutsWorkAfterTypingInAField() {
        Window w;
        QVERIFY(w.open(preset("default.yaml")));
        SimulationController& controller = w.window.document().controller();
        QVERIFY(!controller.isPlaying());
        w.tree()->selectComponent(w.component("gravity"));
        ParameterEditor* g = w.panel()->editor("g");
        QVERIFY(g);
        QAbstractSpinBox* y = qobject_cast<Vec3Editor*>(g)->spinBox(1);
        y->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), y);
        // Typing a letter into a number field is no typing: Space plays at once.
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
        QTRY_VERIFY(controller.isPlaying());
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
        QTRY_VERIFY(!controller.isPlaying());
        // Typing a value and Enter: the value is taken, and the field is left.
        y->selectAll();
        QTest::keyClicks(y, "-5");
        QTest::keyClick(y, Qt::Key_Return);
        QTRY_COMPARE(QApplication::focusWidget(), &w.window.viewport());
        Component* gravity = w.component("gravity");
        const Vec3d value = controller.locked([&] { return gravity->params().getVec3("g"); });
        QCOMPARE(value.y(), -5.0);
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
        QTRY_VERIFY(controller.isPlaying());
        controller.setPlaying(false);
        // R resets wherever the focus is (here the scene tree).
        controller.stepOnce();
        w.tree()->view()->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), w.tree()->view());
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_R);
        QTRY_COMPARE(controller.frame().steps, std::int64_t(0));
        // Escape leaves a field without a value typed.
        y->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), y);
        QTest::keyClick(y, Qt::Key_Escape);
        QTRY_COMPARE(QApplication::focusWidget(), &w.window.viewport());
    }

    void theParametersFitTheirPanel() {
        // At the window's default size, no component of these scenes needs a horizontal
        // scroll bar; a vector's fields sit on a row of their own.
        for (const char* scene : {"default.yaml", "flag.yaml", "turning_ball.yaml"}) {
            Window w;
            QVERIFY(w.open(preset(scene)));
            const std::vector<Component*> all = w.window.document().controller().locked([&] {
                return w.window.document().scene().components();
            });
            QScrollArea* scroll = w.panel()->findChild<QScrollArea*>();
            QVERIFY(scroll);
            for (Component* c : all) {
                w.tree()->selectComponent(c);
                QTest::qWait(20);
                const QString name = QString::fromStdString(c->name());
                QVERIFY2(!scroll->horizontalScrollBar()->isVisible(),
                         qPrintable(QString("%1 in %2: %3 px of content in %4 px")
                                        .arg(name, scene)
                                        .arg(scroll->widget()->minimumSizeHint().width())
                                        .arg(scroll->viewport()->width())));
            }
        }
    }

    void aClickThatTakesTheFocusGrabsNothing() {
        Window w;
        QVERIFY(w.open(preset("curtain.yaml")));
        Viewport& view = w.window.viewport();
        QTest::qWait(200);
        w.tree()->selectComponent(w.component("gravity"));
        QAbstractSpinBox* y = qobject_cast<Vec3Editor*>(w.panel()->editor("g"))->spinBox(1);
        y->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), y);
        // A particle in the middle of the curtain, where the camera frames it.
        const ClothFrame frame = w.window.document().controller().frame();
        const auto pixel = projectToPixel(view.camera().viewProjection(),
                                          Vec2(view.width(), view.height()), frame.positions[500]);
        QVERIFY(pixel);
        const QPointF at(pixel->x(), pixel->y());
        send(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
        QCOMPARE(view.draggedParticle(), std::nullopt);
        QVERIFY(view.hasFocus());
        send(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
        // Now that the viewport has the focus, a click grabs.
        send(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
        QVERIFY(view.draggedParticle().has_value());
        send(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
    }

    void theCameraStaysAboveItsPitchLimitAndResets() {
        Window w;
        QVERIFY(w.open(preset("default.yaml")));
        Viewport& view = w.window.viewport();
        QTest::qWait(200);
        const float yaw = view.camera().yaw();
        // Drag far upwards on the background (a corner, away from the cloth).
        const QPointF corner(10, view.height() - 10);
        send(view, QEvent::MouseButtonPress, corner, Qt::LeftButton, Qt::LeftButton);
        for (int k = 1; k <= 20; ++k) {
            QMouseEvent move(QEvent::MouseMove, corner - QPointF(-10 * k, 40 * k),
                             view.mapToGlobal(corner), Qt::NoButton, Qt::LeftButton,
                             Qt::NoModifier);
            QCoreApplication::sendEvent(&view, &move);
            QVERIFY(view.camera().pitch() >= OrbitCamera::kMinPitch);
            QVERIFY(view.camera().eye().y() > -10);  // the ground of the default scene
        }
        send(view, QEvent::MouseButtonRelease, corner, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(view.camera().pitch(), view.camera().minimumPitch());
        QVERIFY(view.camera().yaw() != yaw);
        // Home resets the view.
        QTest::keyClick(&view, Qt::Key_Home);
        QCOMPARE(view.camera().yaw(), OrbitCamera::kDefaultYaw);
        QCOMPARE(view.camera().pitch(), OrbitCamera::kDefaultPitch);
        // A new scene gets a fresh camera.
        view.camera().orbit(1.0f, 0.3f);
        QVERIFY(w.window.newFromPreset(preset("sphere.yaml"), true));
        QCOMPARE(view.camera().yaw(), OrbitCamera::kDefaultYaw);
    }

    void addOffersEveryKindAndNewMakesTheDefaultCloth() {
        Window w;
        QVERIFY(w.open(preset("default.yaml")));
        // A force selected: still every kind, each with the registry's types.
        w.tree()->selectComponent(w.component("gravity"));
        QMenu* add = w.tree()->addMenu();
        QStringList titles;
        for (QAction* a : add->actions()) {
            QVERIFY(a->menu());
            QVERIFY(!a->menu()->actions().isEmpty());
            titles << a->text();
        }
        QCOMPARE(titles.size(), 4);
        QCOMPARE(titles.front(), SceneTreeModel::groupTitle(ComponentKind::Force));
        for (ComponentKind kind : SceneTreeModel::kGroupKinds)
            QVERIFY(titles.contains(SceneTreeModel::groupTitle(kind)));

        QAction* newScene = w.action("newScene");
        QVERIFY(newScene);
        newScene->trigger();
        EditorDocument& doc = w.window.document();
        QVERIFY(doc.filePath().isEmpty());
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.controller().frame().positions.size(), std::size_t(32 * 32));
        QCOMPARE(doc.controller().locked([&] { return doc.scene().integrator->type(); }),
                 std::string("xpbd"));
    }

    void exportFrameScreenshotAndVideo() {
        Window w;
        QVERIFY(w.open(preset("curtain.yaml")));
        SimulationController& controller = w.window.document().controller();
        for (int k = 0; k < 30; ++k) controller.stepOnce();
        QTemporaryDir dir;

        // The OBJ's vertices are the cloth's positions, value for value.
        const QString obj = dir.filePath("frame.obj");
        QVERIFY(w.window.exportFrame(obj, true));
        const std::vector<Vec3> positions =
            controller.locked([&] { return controller.simulation().cloth().x; });
        QFile file(obj);
        QVERIFY(file.open(QIODevice::ReadOnly));
        std::vector<Vec3> read;
        for (const QByteArray& line : file.readAll().split('\n')) {
            if (!line.startsWith("v ")) continue;
            const QList<QByteArray> parts = line.split(' ');
            QCOMPARE(parts.size(), 4);
            read.emplace_back(std::strtof(parts[1].constData(), nullptr),
                              std::strtof(parts[2].constData(), nullptr),
                              std::strtof(parts[3].constData(), nullptr));
        }
        QCOMPARE(read.size(), positions.size());
        for (std::size_t p = 0; p < read.size(); ++p) QCOMPARE(read[p], positions[p]);

        // The screenshot is the viewport's size in device pixels.
        const QString png = dir.filePath("shot.png");
        QVERIFY(w.window.saveScreenshot(png, true));
        const QImage shot(png);
        const qreal ratio = w.window.viewport().devicePixelRatioF();
        QCOMPARE(shot.size(), QSize(qRound(w.window.viewport().width() * ratio),
                                    qRound(w.window.viewport().height() * ratio)));
        QVERIFY(clothPixels(shot) > 0);

        // Record Video: a PNG per frame while simulating; without ffmpeg it says so.
        VideoRecorder& recorder = w.window.videoRecorder();
        recorder.setUseFfmpeg(false);
        const QString frames = dir.filePath("video");
        QVERIFY(recorder.start(frames, 30));
        QSignalSpy finished(&recorder, &VideoRecorder::finished);
        controller.setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(recorder.frameCount() >= 3, 10000);
        controller.setPlaying(false);
        recorder.stop();
        QCOMPARE(finished.count(), 1);
        QVERIFY(finished.first().at(0).toString().contains("ffmpeg is not installed"));
        QCOMPARE(finished.first().at(1).toBool(), false);
        const QStringList written = QDir(frames).entryList({"frame_*.png"}, QDir::Files);
        QCOMPARE(written.size(), recorder.frameCount());
        QCOMPARE(QImage(QDir(frames).filePath(written.front())).size(), shot.size());

        // With ffmpeg, the same recording ends in an MP4 of every frame, as ffprobe counts them.
        const QString ffprobe = QStandardPaths::findExecutable("ffprobe");
        if (VideoRecorder::ffmpegProgram().isEmpty() || ffprobe.isEmpty()) {
            qInfo("ffmpeg or ffprobe is not installed: the MP4 is not checked");
            return;
        }
        recorder.setUseFfmpeg(true);
        const QString video = dir.filePath("video_mp4");
        QVERIFY(recorder.start(video, 30));
        QSignalSpy done(&recorder, &VideoRecorder::finished);
        controller.setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(recorder.frameCount() >= 5, 10000);
        controller.setPlaying(false);
        recorder.stop();
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 30000);
        QVERIFY2(done.first().at(1).toBool(), qPrintable(done.first().at(0).toString()));
        const QString mp4 = QDir(video).filePath("video.mp4");
        QVERIFY2(QFileInfo(mp4).size() > 0, qPrintable(mp4));
        QProcess probe;
        probe.start(ffprobe, {"-v", "error", "-count_frames", "-select_streams", "v:0",
                              "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", mp4});
        QVERIFY(probe.waitForFinished(30000));
        QCOMPARE(QString::fromLatin1(probe.readAllStandardOutput()).trimmed().toInt(),
                 recorder.frameCount());
    }

    void theLegendPresetsAndNotes() {
        Window w;
        QVERIFY(w.open(preset("curtain.yaml")));
        Viewport& view = w.window.viewport();
        // The heat map's legend shows with it, with its scale.
        HeatMapLegend* legend = view.heatMapLegend();
        QVERIFY(!legend->isVisible());
        view.options().strainHeatMap = true;
        view.options().strainRange = 0.1;
        view.update();
        QTRY_VERIFY(legend->isVisible());
        QCOMPARE(legend->labels().front(), QString("0 %"));
        QCOMPARE(legend->labels().back(), QString("\u2265 10 %"));
        QVERIFY(view.rect().contains(legend->geometry()));
        QTest::qWait(100);
        dump(w.window.grab().toImage(), "heat-map-legend");

        // Every preset with its description.
        QMenu* presets = w.window.findChild<QMenu*>("presetMenu");
        QVERIFY(presets);
        QVERIFY(!presets->actions().isEmpty());
        for (QAction* a : presets->actions())
            QVERIFY2(a->text().contains(" — "), qPrintable(a->text()));

        // A mesh with triangles of no area: the notes say so in the window.
        QVERIFY(!w.window.loaderNotes().isVisible());
        QVERIFY(w.window.openFile(
            QString::fromStdString(test::dataPath("bad/mesh_zero_area_triangles.yaml")), true));
        QVERIFY(!w.window.loaderNotes().notes().isEmpty());
        QVERIFY(w.window.loaderNotes().isVisible());
        QVERIFY2(w.window.loaderNotes().detailsText().contains("mesh_zero_area_triangles.yaml:"),
                 qPrintable(w.window.loaderNotes().detailsText()));
        QTest::qWait(100);
        dump(w.window.grab().toImage(), "loader-notes");
    }

    void theHelpAndDragSpringDialogs() {
        Window w;
        QVERIFY(w.open(preset("default.yaml")));
        // Keyboard Shortcuts lists the menus' shortcuts, read from their actions.
        ShortcutsDialog shortcuts(w.window);
        const QList<ShortcutsDialog::Entry> entries = ShortcutsDialog::entries(w.window);
        const auto has = [&](const QString& keys, const QString& what) {
            return std::any_of(entries.begin(), entries.end(), [&](const auto& e) {
                return e.keys == keys && e.what.contains(what);
            });
        };
        QVERIFY(has("Space", "Play"));
        QVERIFY(has("Home", "Reset View"));
        QVERIFY(has("H", "Strain Heat Map"));
        QCOMPARE(shortcuts.table()->rowCount(), int(entries.size()));
        shortcuts.show();
        QVERIFY(QTest::qWaitForWindowExposed(&shortcuts));
        dump(shortcuts.grab().toImage(), "keyboard-shortcuts");
        shortcuts.close();
        DragSpringDialog spring(w.window.document().controller().dragSpring(), &w.window);
        spring.show();
        QVERIFY(QTest::qWaitForWindowExposed(&spring));
        dump(spring.grab().toImage(), "drag-spring");
        QCOMPARE(spring.settings().maxForce,
                 w.window.document().controller().dragSpring().maxForce);
        // The panel of a component with vectors: each vector on a row of its own.
        w.tree()->selectComponent(w.component("wind"));
        QTest::qWait(100);
        dump(w.window.grab().toImage(), "parameters-vectors");
    }
};

QTEST_MAIN(TestWindowFeatures)
#include "test_render_window_features.moc"
