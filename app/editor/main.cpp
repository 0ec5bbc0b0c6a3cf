// weft-editor [SCENE.yaml] [--plugin-dir DIR]... [--paused] [--screenshot FILE [--after S]]
//             [--set NAME.PARAM=VALUE]... [--pin VERTEX]... [--autosave-interval S]
//             [--recovery ask|recover|discard|later]
// Opens the scene (by default the preset scenes/default.yaml) and starts simulating.
// --screenshot saves the window to FILE after S seconds (default 3) and quits: how the
// README's picture is made. --set and --pin edit the scene once it is open, each as one undo
// step (CommandLineEdits.h); a refused one is said on stderr. At start, the recovery files of
// editors that did not close normally are offered (MainWindow::offerRecovery); --recovery answers
// without the dialog.

#include "CommandLineEdits.h"
#include "EditorDocument.h"
#include "MainWindow.h"
#include "SceneAutosave.h"

#include <weft/Registry.h>
#include <weft/Version.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <optional>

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
    QCommandLineOption set("set",
                           "Set a parameter once the scene is open, as an edit (the NAME.PARAM "
                           "and cloth.FIELD of weft run --set; repeatable).",
                           "NAME.PARAM=VALUE");
    QCommandLineOption pin("pin", "Pin a vertex once the scene is open, as an edit (repeatable).",
                           "VERTEX");
    QCommandLineOption autosaveInterval(
        "autosave-interval",
        "Write the recovery file every S seconds in this session (the setting is kept as it is).",
        "S");
    QCommandLineOption recovery("recovery",
                                "What to do with the scenes of editors that did not close "
                                "normally: ask (default), recover, discard or later.",
                                "ANSWER", "ask");
    parser.addOption(pluginDir);
    parser.addOption(paused);
    parser.addOption(screenshot);
    parser.addOption(after);
    parser.addOption(set);
    parser.addOption(pin);
    parser.addOption(autosaveInterval);
    parser.addOption(recovery);
    parser.process(app);

    // Bad arguments are refused before anything is opened or written (exit code 2, as weft's).
    const auto refuse = [](const QString& message) {
        std::fprintf(stderr, "weft-editor: %s\n", qPrintable(message));
        return 2;
    };
    std::optional<double> interval;
    if (parser.isSet(autosaveInterval)) {
        bool ok = false;
        const double seconds = parser.value(autosaveInterval).toDouble(&ok);
        if (!ok || !(seconds >= weft::editor::SceneAutosave::kMinInterval) ||
            seconds > weft::editor::SceneAutosave::kMaxInterval)
            return refuse(QString("--autosave-interval %1: expected seconds from %2 to %3")
                              .arg(parser.value(autosaveInterval))
                              .arg(weft::editor::SceneAutosave::kMinInterval)
                              .arg(weft::editor::SceneAutosave::kMaxInterval));
        interval = seconds;
    }
    using weft::editor::RecoveryChoice;
    std::optional<RecoveryChoice> recoveryAnswer;
    const QString answer = parser.value(recovery);
    if (answer == "recover")
        recoveryAnswer = RecoveryChoice::Recover;
    else if (answer == "discard")
        recoveryAnswer = RecoveryChoice::Discard;
    else if (answer == "later")
        recoveryAnswer = RecoveryChoice::Later;
    else if (answer != "ask")
        return refuse(
            QString("--recovery %1: expected ask, recover, discard or later").arg(answer));

    std::vector<std::filesystem::path> dirs;
    for (const QString& dir : parser.values(pluginDir)) dirs.emplace_back(dir.toStdString());
    weft::Registry registry;
    registry.loadDirectories(weft::Registry::searchPath(dirs));

    weft::editor::MainWindow window(registry);
    if (interval) window.autosave().setInterval(*interval);
    window.show();
    window.reportPluginProblems();
    // A recovered scene takes the place of the one the command line names; it is simulated
    // again to its time and then stays paused there.
    const bool recovered = window.offerRecovery(recoveryAnswer, recoveryAnswer.has_value());
    const QStringList positional = parser.positionalArguments();
    const bool opened =
        recovered ||
        (positional.isEmpty()
             ? window.newFromPreset(
                   QDir(weft::editor::MainWindow::presetDirectory()).filePath("default.yaml"))
             : window.openFile(positional.front()));
    if (opened) {
        // A refused edit changes nothing and is said; the editor goes on with the others (it
        // may hold a recovered scene, which exiting here would lose).
        const auto said = [&window](bool done, const QString& error) {
            if (done) return;
            std::fprintf(stderr, "weft-editor: %s\n", qPrintable(error));
            window.statusBar()->showMessage(error, 15000);
        };
        QString error;
        for (const QString& assignment : parser.values(set))
            said(weft::editor::applyAssignment(window.document(), assignment, &error), error);
        for (const QString& vertex : parser.values(pin))
            said(weft::editor::applyPin(window.document(), vertex, &error), error);
    }
    if (opened && !recovered && !parser.isSet(paused))
        window.document().controller().setPlaying(true);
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
