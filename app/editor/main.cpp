// weft-editor [SCENE.yaml] [--plugin-dir DIR]... [--paused] [--screenshot FILE [--after S]]
// Opens the scene (by default the preset scenes/default.yaml) and starts simulating.
// --screenshot saves the window to FILE after S seconds (default 3) and quits: how the
// README's picture is made.

#include "EditorDocument.h"
#include "MainWindow.h"

#include <weft/Registry.h>
#include <weft/Version.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>

int main(int argc, char** argv) {
    // The viewport renders with OpenGL 3.3 core; set before the application exists.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setOrganizationName("Weft");
    QApplication::setApplicationName("weft-editor");
    QApplication::setApplicationVersion(WEFT_VERSION_STRING);

    QCommandLineParser parser;
    parser.setApplicationDescription("Weft cloth editor");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("scene", "The scene to open (default: the preset default.yaml).");
    QCommandLineOption pluginDir("plugin-dir", "Search DIR for plugins first (repeatable).", "DIR");
    QCommandLineOption paused("paused", "Open the scene without starting the simulation.");
    QCommandLineOption screenshot("screenshot", "Save the window to FILE, then quit.", "FILE");
    QCommandLineOption after("after", "Seconds to wait before --screenshot (default 3).", "S", "3");
    parser.addOption(pluginDir);
    parser.addOption(paused);
    parser.addOption(screenshot);
    parser.addOption(after);
    parser.process(app);

    std::vector<std::filesystem::path> dirs;
    for (const QString& dir : parser.values(pluginDir)) dirs.emplace_back(dir.toStdString());
    weft::Registry registry;
    registry.loadDirectories(weft::Registry::searchPath(dirs));

    weft::editor::MainWindow window(registry);
    window.show();
    window.reportPluginProblems();
    const QStringList positional = parser.positionalArguments();
    const bool opened =
        positional.isEmpty()
            ? window.newFromPreset(
                  QDir(weft::editor::MainWindow::presetDirectory()).filePath("default.yaml"))
            : window.openFile(positional.front());
    if (opened && !parser.isSet(paused)) window.document().controller().setPlaying(true);
    if (parser.isSet(screenshot)) {
        const QString file = parser.value(screenshot);
        const int delay = static_cast<int>(1000 * parser.value(after).toDouble());
        QTimer::singleShot(delay, &window, [&window, file] {
            if (!window.grab().save(file))
                std::fprintf(stderr, "weft-editor: cannot save %s\n", qPrintable(file));
            window.document().controller().setPlaying(false);
            QApplication::exit(0);
        });
    }
    return app.exec();
}
