// The editor's window as a user drives it (under xvfb-run: the viewport needs OpenGL): open
// and save through the window's file actions give back the same scene, a bad scene leaves
// the current one in place, and the window shows the cloth.

#include "EditorDocument.h"
#include "GLDriverResidency.h"
#include "MainWindow.h"
#include "TestSupport.h"
#include "Viewport.h"

#include <weft/SceneIO.h>

#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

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
}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void cleanupTestCase() { test::keepGLDriverLoaded(); }

    void openSaveReopen() {
        MainWindow window(test::plugins());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(dataScene("cli_small.yaml"), true));
        QVERIFY(window.windowTitle().startsWith("cli_small.yaml"));
        QTemporaryDir dir;
        const QString first = dir.filePath("first.yaml");
        QVERIFY(window.saveFileAs(first, true));
        QVERIFY(window.windowTitle().startsWith("first.yaml"));
        QVERIFY(window.openFile(first, true));
        const QString second = dir.filePath("second.yaml");
        QVERIFY(window.saveFileAs(second, true));
        QCOMPARE(readAll(second), readAll(first));
        QVERIFY(readAll(first).contains("name: Small curtain"));
    }

    void aBadSceneKeepsTheCurrentOne() {
        MainWindow window(test::plugins());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(dataScene("cli_small.yaml"), true));
        const QString before = window.windowTitle();
        QVERIFY(!window.openFile(dataScene("cli_bad.yaml"), true));
        QVERIFY(!window.openFile(dataScene("cli_bad_pins.yaml"), true));
        QCOMPARE(window.windowTitle(), before);
        QCOMPARE(window.document().controller().frame().positions.size(), std::size_t(30));
    }

    void theWindowShowsTheCloth() {
        MainWindow window(test::plugins());
        window.resize(1000, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.newFromPreset(MainWindow::presetDirectory() + "/curtain.yaml", true));
        window.viewport().frameCloth();
        QTest::qWait(300);
        const QImage image = window.viewport().grabFramebuffer();
        QVERIFY(!image.isNull());
        // The framed curtain covers the middle of the view; the background is dark grey.
        const QColor centre = image.pixelColor(image.width() / 2, image.height() / 2);
        const QColor corner = image.pixelColor(2, 2);
        QVERIFY2(centre != corner, qPrintable(centre.name() + " " + corner.name()));
        QVERIFY2(centre.red() > centre.blue(),
                 qPrintable(centre.name()));  // the cloth's warm colour
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_render_main_window.moc"
