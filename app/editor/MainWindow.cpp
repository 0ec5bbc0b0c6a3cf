#include "MainWindow.h"

#include "AnimationExportJob.h"
#include "ClothPanel.h"
#include "DragSpringDialog.h"
#include "EditorDocument.h"
#include "ExportAnimationDialog.h"
#include "ExportProgress.h"
#include "FrameExport.h"
#include "LoaderNotes.h"
#include "MeshGroupsDialog.h"
#include "ParameterPanel.h"
#include "PlotsDock.h"
#include "PluginWatcher.h"
#include "PluginsDialog.h"
#include "RecoveryFile.h"
#include "RecoverySessions.h"
#include "SceneAutosave.h"
#include "SceneTreePanel.h"
#include "ShortcutFilter.h"
#include "ShortcutsDialog.h"
#include "TimelineDock.h"
#include "VideoRecorder.h"
#include "Viewport.h"

#include <weft/AnimationRecording.h>
#include <weft/Registry.h>
#include <weft/SceneIO.h>
#include <weft/StepFailureText.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <cmath>
#include <cstdio>
#include <utility>

namespace weft::editor {

namespace {
constexpr int kMaxRecentFiles = 8;
const char* kRecentKey = "recentFiles";
const char* kSceneFilter = "Weft scenes (*.yaml *.yml);;All files (*)";
}  // namespace

MainWindow::MainWindow(Registry& registry, QWidget* parent)
    : QMainWindow(parent), registry_(registry), document_(new EditorDocument(registry, this)) {
    viewport_ = new Viewport(*document_, this);
    setCentralWidget(viewport_);
    recorder_ = new VideoRecorder(*viewport_, document_->controller(), this);
    autosave_ = new SceneAutosave(*document_, defaultRecoveryFolder(), this);
    connect(autosave_, &SceneAutosave::failed, this, [this](const QString& message) {
        // Not a message box: it would come back at every interval.
        std::fprintf(stderr, "weft-editor: %s\n", qPrintable(message));
        statusBar()->showMessage(message, 15000);
    });
    document_->controller().setDragSpring(loadDragSpringSettings());
    createDocks();
    createMenus();
    new ShortcutFilter(this, viewport_);

    notes_ = new LoaderNotes(this);
    statusBar()->addPermanentWidget(notes_);
    connect(document_, &EditorDocument::sceneReplaced, this, [this] {
        notes_->setNotes(document_->buildNotes());
        if (!notes_->notes().isEmpty()) statusBar()->showMessage(notes_->notes().front(), 10000);
    });
    statusLabel_ = new QLabel(this);
    statusBar()->addPermanentWidget(statusLabel_);
    auto* statusTimer = new QTimer(this);
    connect(statusTimer, &QTimer::timeout, this, &MainWindow::updateStatus);
    statusTimer->start(250);

    connect(document_, &EditorDocument::fileStateChanged, this, &MainWindow::updateTitle);
    connect(document_, &EditorDocument::sceneReplaced, this, &MainWindow::updateTitle);
    connect(&document_->controller(), &SimulationController::simulationFailed, this,
            &MainWindow::onSimulationFailed);
    connect(&document_->controller(), &SimulationController::playingChanged, this,
            [this](bool playing) { playAction_->setChecked(playing); });
    connect(viewport_, &Viewport::statusMessage, this,
            [this](const QString& message) { statusBar()->showMessage(message, 4000); });

    watcher_ = new PluginWatcher(*document_, this);
    connect(watcher_, &PluginWatcher::reloaded, this, &MainWindow::onPluginReloaded);
    // A reload replaces components; the selection follows to the new instance once the tree
    // (connected first) has its new rows.
    connect(document_, &EditorDocument::componentReplaced, this,
            [this](Component* before, Component* after) {
                if (sceneTree_->selectedComponent() == before) reselect_ = after;
            });
    connect(document_, &EditorDocument::componentsChanged, this, [this] {
        if (reselect_) sceneTree_->selectComponent(std::exchange(reselect_, nullptr));
    });

    resize(1280, 800);
    viewport_->setFocus();
    updateTitle();
    updateRecentMenu();
}

MainWindow::~MainWindow() {
    timeline_->stopBake();  // its thread steps the document's simulation
}

QString MainWindow::presetDirectory() {
    const QString installed = QCoreApplication::applicationDirPath() + "/../share/weft/scenes";
    if (QFileInfo::exists(installed + "/default.yaml")) return QDir(installed).canonicalPath();
    return QStringLiteral(WEFT_SOURCE_SCENES_DIR);
}

void MainWindow::reportPluginProblems() {
    int failed = 0;
    for (const PluginFileInfo& file : registry_.files()) {
        if (file.status == PluginStatus::Loaded) continue;
        ++failed;
        std::fprintf(stderr, "weft-editor: plugin %s: %s: %s\n", file.file.c_str(),
                     pluginStatusName(file.status), file.message.c_str());
    }
    if (failed)
        statusBar()->showMessage(tr("%n plugin file(s) failed to load: see Plugins > Plugins…",
                                    nullptr, failed),
                                 10000);
}

void MainWindow::createDocks() {
    sceneTree_ = new SceneTreePanel(*document_, this);
    auto* treeDock = new QDockWidget(tr("Scene"), this);
    treeDock->setObjectName("sceneDock");
    treeDock->setWidget(sceneTree_);
    addDockWidget(Qt::LeftDockWidgetArea, treeDock);

    // One dock for the selected row: a component's parameters, or the cloth's panel.
    parameterPanel_ = new ParameterPanel(*document_, this);
    clothPanel_ = new ClothPanel(*document_, this);
    auto* panels = new QStackedWidget(this);
    panels->addWidget(parameterPanel_);
    panels->addWidget(clothPanel_);
    auto* panelDock = new QDockWidget(tr("Parameters"), this);
    panelDock->setObjectName("parameterDock");
    panelDock->setWidget(panels);
    addDockWidget(Qt::RightDockWidgetArea, panelDock);

    connect(sceneTree_, &SceneTreePanel::componentSelected, parameterPanel_,
            &ParameterPanel::setComponent);
    connect(sceneTree_, &SceneTreePanel::clothSelected, panels, [this, panels](bool cloth) {
        panels->setCurrentWidget(cloth ? static_cast<QWidget*>(clothPanel_) : parameterPanel_);
    });

    // The plots above the time bar, both across the bottom.
    plots_ = new PlotsDock(document_->controller(), this);
    auto* plotsDock = new QDockWidget(tr("Plots"), this);
    plotsDock->setObjectName("plotsDock");
    plotsDock->setWidget(plots_);
    addDockWidget(Qt::BottomDockWidgetArea, plotsDock);
    timeline_ = new TimelineDock(*document_, this);
    auto* timelineDock = new QDockWidget(tr("Timeline"), this);
    timelineDock->setObjectName("timelineDock");
    timelineDock->setWidget(timeline_);
    splitDockWidget(plotsDock, timelineDock, Qt::Vertical);
    resizeDocks({plotsDock}, {200}, Qt::Vertical);
    connect(timeline_, &TimelineDock::statusMessage, this,
            [this](const QString& message) { statusBar()->showMessage(message, 10000); });
    if (!timeline_->limitNote().isEmpty()) {
        std::fprintf(stderr, "weft-editor: %s\n", qPrintable(timeline_->limitNote()));
        statusBar()->showMessage(timeline_->limitNote(), 10000);
    }
}

void MainWindow::createMenus() {
    SimulationController& controller = document_->controller();

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this,
                    [this] {
                        if (maybeSave()) newScene();
                    })
        ->setObjectName("newScene");
    QMenu* presets = file->addMenu(tr("&New from Preset"));
    presets->setObjectName("presetMenu");
    presets->setToolTipsVisible(true);
    const QDir presetDir(presetDirectory());
    for (const QString& name : presetDir.entryList({"*.yaml"}, QDir::Files, QDir::Name)) {
        const QString path = presetDir.filePath(name);
        // Each preset with its scene's one-line description.
        const QString description = QString::fromStdString(sceneDescription(path.toStdString()));
        const QString base = QFileInfo(name).completeBaseName();
        QAction* preset =
            presets->addAction(description.isEmpty() ? base
                                                     : base + QStringLiteral(" — ") + description,
                               this, [this, path] {
                                   if (maybeSave()) newFromPreset(path);
                               });
        preset->setData(path);
        preset->setStatusTip(description);
    }
    file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
        if (maybeSave()) openDialog();
    });
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { saveFile(); });
    file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, [this] { saveAsDialog(); });
    file->addAction(tr("Auto&save Interval…"), this, &MainWindow::autosaveIntervalDialog)
        ->setObjectName("autosaveInterval");
    file->addSeparator();
    file->addAction(tr("Export &Animation…"), this, [this] { exportAnimationDialog(); });
    file->addAction(timeline_->exportCacheAction());
    createExtraMenus(file);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = document_->undoStack().createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = document_->undoStack().createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    playAction_ = simulation->addAction(tr("&Play"));
    playAction_->setCheckable(true);
    playAction_->setShortcut(Qt::Key_Space);
    connect(playAction_, &QAction::toggled, this,
            [&controller](bool on) { controller.setPlaying(on); });
    QAction* step = simulation->addAction(tr("&Step"), QKeySequence(Qt::Key_Period), this,
                                          [&controller] { controller.stepOnce(); });
    QAction* reset = simulation->addAction(tr("&Reset"), QKeySequence(Qt::Key_R), this,
                                           [&controller] { controller.reset(); });
    simulation->addAction(timeline_->bakeAction());
    simulation->addSeparator();
    simulation->addAction(tr("Release &Pins"), QKeySequence(Qt::Key_P), this,
                          [this] { viewport_->releaseAllPins(); });
    simulation->addAction(tr("Select Next Pin to &Move"), QKeySequence(Qt::Key_M), this,
                          [this] { viewport_->selectNextPin(); });
    simulation->addSeparator();
    simulation->addAction(tr("Mesh &Groups…"), this, [this] {
        MeshGroupsDialog dialog(*document_, this);
        dialog.exec();
    });
    QMenu* threads = simulation->addMenu(tr("&Threads"));
    for (int count : {1, 2}) {
        threads->addAction(tr("%n thread(s)", nullptr, count), this,
                           [&controller, count] { controller.setThreads(count); });
    }

    QMenu* view = menuBar()->addMenu(tr("&View"));
    ViewOptions& options = viewport_->options();
    auto toggle = [this, view](const QString& text, bool& flag, const QKeySequence& key) {
        QAction* action = view->addAction(text);
        action->setCheckable(true);
        action->setChecked(flag);
        action->setShortcut(key);
        connect(action, &QAction::toggled, this, [this, &flag](bool on) {
            flag = on;
            viewport_->update();
        });
    };
    toggle(tr("&Wireframe"), options.wireframe, QKeySequence(Qt::Key_W));
    toggle(tr("S&prings"), options.springs, QKeySequence(Qt::Key_S));
    toggle(tr("P&articles"), options.particles, QKeySequence(Qt::Key_A));
    toggle(tr("Strain &Heat Map"), options.strainHeatMap, QKeySequence(Qt::Key_H));
    toggle(tr("&Colliders"), options.colliders, QKeySequence(Qt::Key_C));
    toggle(tr("&Overlays"), options.overlays, QKeySequence(Qt::Key_O));
    view->addSeparator();
    toggle(tr("&Keep Pinned After Drag"), options.keepPinnedAfterDrag, QKeySequence(Qt::Key_K));
    view->addAction(tr("&Frame Cloth"), QKeySequence(Qt::Key_F), this,
                    [this] { viewport_->frameCloth(); });
    view->addAction(tr("&Reset View"), QKeySequence(Qt::Key_Home), this,
                    [this] { viewport_->resetView(); });
    toggle(tr("F&ollow Cloth"), options.followCloth, QKeySequence());
    view->addAction(tr("&Drag Spring…"), this, [this] {
        DragSpringDialog dialog(document_->controller().dragSpring(), this);
        if (dialog.exec() != QDialog::Accepted) return;
        document_->controller().setDragSpring(dialog.settings());
        saveDragSpringSettings(dialog.settings());
    });

    QMenu* plugins = menuBar()->addMenu(tr("&Plugins"));
    plugins->addAction(tr("&Plugins…"), this, &MainWindow::showPlugins);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard Shortcuts"), QKeySequence::HelpContents, this,
                    [this] { ShortcutsDialog(*this).exec(); })
        ->setObjectName("keyboardShortcuts");
    help->addAction(
            tr("&About Weft"), this,
            [this] {
                QMessageBox::about(
                    this, tr("About Weft"),
                    tr("<p><b>Weft</b> %1</p><p>A plugin-based cloth simulation framework: a "
                       "mass-spring cloth whose forces, integrators, colliders and constraints are "
                       "plugins loaded at run time.</p><p>Qt %2</p>")
                        .arg(QCoreApplication::applicationVersion(),
                             QString::fromLatin1(qVersion())));
            })
        ->setObjectName("about");

    QToolBar* toolbar = addToolBar(tr("Simulation"));
    toolbar->setObjectName("simulationToolbar");
    toolbar->addAction(playAction_);
    toolbar->addAction(step);
    toolbar->addAction(reset);
    toolbar->addSeparator();
    toolbar->addAction(undo);
    toolbar->addAction(redo);
}

void MainWindow::updateTitle() {
    setWindowTitle(QString("%1[*] — Weft").arg(document_->displayName()));
    setWindowModified(document_->isModified());
}

void MainWindow::updateStatus() {
    const SimulationStats s = document_->controller().stats();
    statusLabel_->setText(
        QString("t = %1 s   %2 steps/s   %3 ms/step   %4 particles   %5 springs   "
                "%6 torn   max strain %7 %")
            .arg(s.time, 0, 'f', 3)
            .arg(s.stepsPerSecond, 0, 'f', 0)
            .arg(s.msPerStep, 0, 'f', 3)
            .arg(s.particles)
            .arg(s.springs)
            .arg(s.tornSprings)
            .arg(100.0 * s.maxStrain, 0, 'f', 2) +
        "   " + document_->controller().cache().describe());
}

bool MainWindow::openFile(const QString& path, bool quiet) {
    QString error;
    if (!document_->open(path, &error)) {
        if (!quiet) showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    addRecentFile(document_->filePath());
    return true;
}

bool MainWindow::newFromPreset(const QString& path, bool quiet) {
    QString error;
    if (!document_->newFromPreset(path, &error)) {
        if (!quiet) showError(tr("Cannot load preset %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    return true;
}

bool MainWindow::newScene(bool quiet) {
    QString error;
    if (!document_->newScene(&error)) {
        if (!quiet) showError(tr("Cannot make a new scene"), error);
        return false;
    }
    return true;
}

bool MainWindow::exportFrame(const QString& path, bool quiet) {
    QString error;
    if (!exportFrameAsObj(*document_, path, &error)) {
        if (!quiet) showError(tr("Export Frame"), error);
        return false;
    }
    statusBar()->showMessage(tr("Exported the frame to %1").arg(path), 6000);
    return true;
}

bool MainWindow::saveScreenshot(const QString& path, bool quiet) {
    QString error;
    if (!editor::saveScreenshot(*viewport_, path, &error)) {
        if (!quiet) showError(tr("Screenshot"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved the screenshot to %1").arg(path), 6000);
    return true;
}

void MainWindow::createExtraMenus(QMenu* file) {
    file->addAction(tr("Export &Frame as OBJ…"), this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Export Frame as OBJ"),
                                                    QDir::home().filePath("frame.obj"),
                                                    tr("Wavefront OBJ (*.obj)"));
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += ".obj";
        exportFrame(path);
    });
    file->addAction(tr("Scree&nshot…"), this, [this] {
        QString path =
            QFileDialog::getSaveFileName(this, tr("Screenshot"), QDir::home().filePath("weft.png"),
                                         tr("PNG images (*.png)"));
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += ".png";
        saveScreenshot(path);
    });
    recordAction_ = file->addAction(tr("Record &Video"));
    recordAction_->setCheckable(true);
    recordAction_->setToolTip(tr("Record the viewport while simulating: PNG frames, and an MP4 "
                                 "where ffmpeg is installed"));
    connect(recordAction_, &QAction::toggled, this, &MainWindow::toggleRecording);
    connect(recorder_, &VideoRecorder::finished, this,
            [this](const QString& message, bool) { statusBar()->showMessage(message, 20000); });
}

void MainWindow::toggleRecording(bool on) {
    if (!on) {
        recorder_->stop();
        return;
    }
    const QString folder =
        QFileDialog::getExistingDirectory(this, tr("Record Video into Folder"), QDir::homePath());
    QString error;
    if (folder.isEmpty() || !recorder_->start(folder, 30.0, &error)) {
        if (!error.isEmpty()) showError(tr("Record Video"), error);
        const QSignalBlocker block(recordAction_);
        recordAction_->setChecked(false);
        return;
    }
    statusBar()->showMessage(tr("Recording into %1 while the simulation runs%2")
                                 .arg(folder,
                                      VideoRecorder::ffmpegProgram().isEmpty()
                                          ? tr(" (PNG frames only: ffmpeg is not installed)")
                                          : tr(" (an MP4 is made when the recording stops)")),
                             10000);
}

bool MainWindow::saveFile(bool quiet) {
    if (document_->filePath().isEmpty()) return quiet ? false : saveAsDialog();
    QString error;
    if (!document_->save(&error)) {
        if (!quiet) showError(tr("Cannot save"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(document_->filePath()), 3000);
    return true;
}

bool MainWindow::saveFileAs(const QString& path, bool quiet) {
    QString error;
    if (!document_->saveAs(path, &error)) {
        if (!quiet) showError(tr("Cannot save %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    addRecentFile(document_->filePath());
    return true;
}

void MainWindow::openDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open Scene"), presetDirectory(), kSceneFilter);
    if (!path.isEmpty()) openFile(path);
}

bool MainWindow::saveAsDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save Scene As"), document_->filePath(),
                                                kSceneFilter);
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += ".yaml";
    return saveFileAs(path);
}

bool MainWindow::maybeSave() {
    if (!document_->isModified()) return true;
    const auto answer =
        QMessageBox::warning(this, tr("Unsaved changes"),
                             tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                             QMessageBox::Save);
    if (answer == QMessageBox::Save) return saveFile();
    return answer == QMessageBox::Discard;
}

void MainWindow::exportAnimationDialog() {
    if (!document_->hasScene()) return;
    const QString scenePath = document_->filePath();
    const QString suggested = scenePath.isEmpty() ? QDir::home().filePath("animation")
                                                  : QFileInfo(scenePath).path() + "/" +
                                                        QFileInfo(scenePath).completeBaseName();
    ExportAnimationDialog dialog(suggested, this);
    if (dialog.exec() == QDialog::Accepted) startAnimationExport(dialog.settings());
}

AnimationExportJob* MainWindow::startAnimationExport(const AnimationExportSettings& settings,
                                                     bool quiet) {
    // The scene as it is now, as text: the job simulates a copy and the editor goes on.
    std::string yaml, sceneFile;
    AnimationExportSettings withTexture = settings;
    document_->controller().locked([&] {
        yaml = sceneToYaml(document_->scene());
        withTexture.options.texture = sceneTexture(document_->scene());
        sceneFile = document_->filePath().isEmpty()
                        ? (document_->scene().baseDirectory() / "untitled.yaml").string()
                        : document_->filePath().toStdString();
    });
    auto* job =
        new AnimationExportJob(registry_, std::move(yaml), std::move(sceneFile), withTexture, this);
    try {
        job->start();
    } catch (const std::exception& e) {
        delete job;
        if (!quiet) showError(tr("Export Animation"), QString::fromUtf8(e.what()));
        return nullptr;
    }
    followExport(job, this, tr("Export Animation"),
                 tr("Exporting %1…").arg(QString::fromStdString(settings.path.filename().string())),
                 quiet, [this, quiet](bool written, bool cancelled, const QString& message) {
                     statusBar()->showMessage(message, 10000);
                     if (!written && !cancelled && !quiet)
                         showError(tr("Export Animation"), message);
                 });
    return job;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (maybeSave()) {
        document_->controller().setPlaying(false);
        autosave_->remove();  // a clean exit leaves nothing to recover
        event->accept();
    } else {
        event->ignore();
    }
}

void MainWindow::autosaveIntervalDialog() {
    bool ok = false;
    const int seconds = QInputDialog::getInt(
        this, tr("Autosave Interval"),
        tr("Write a recovery copy of the scene every (seconds; also at once after a component, "
           "cloth or pin edit):"),
        static_cast<int>(std::lround(autosave_->interval())), 1,
        static_cast<int>(SceneAutosave::kMaxInterval), 1, &ok);
    if (!ok) return;
    autosave_->setInterval(seconds);
    SceneAutosave::saveInterval(seconds);
    statusBar()->showMessage(tr("Autosave every %n second(s) to %1", nullptr, seconds)
                                 .arg(QDir::toNativeSeparators(autosave_->folder())),
                             6000);
}

bool MainWindow::offerRecovery(std::optional<RecoveryChoice> answer, bool quiet) {
    const auto report = [&](const QString& title, const QString& message) {
        statusBar()->showMessage(title, 15000);
        if (quiet)
            std::fprintf(stderr, "weft-editor: %s\n%s\n", qPrintable(title), qPrintable(message));
        else
            showError(title, message);
    };
    for (OrphanedRecovery& orphan : findOrphanedRecoveries(autosave_->folder())) {
        QString problem;
        const std::optional<RecoveryRecord> record = readRecoveryFile(orphan.path(), &problem);
        RecoveryChoice choice = RecoveryChoice::Later;
        if (answer) {
            choice = *answer;
        } else {
            RecoveryDialog dialog(orphan.path(), record ? &*record : nullptr, problem, this);
            dialog.exec();
            choice = dialog.choice();
        }
        if (choice == RecoveryChoice::Later) return false;  // the files stay, unlocked
        if (choice == RecoveryChoice::Discard) {
            orphan.discard();
            statusBar()->showMessage(tr("Discarded the recovery file %1").arg(orphan.path()), 6000);
            continue;
        }
        const QString kept = tr("The recovery file %1 stays; Discard at the next start removes it.")
                                 .arg(QDir::toNativeSeparators(orphan.path()));
        if (!record) {
            report(tr("Cannot recover the scene"), problem + "\n\n" + kept);
            return false;
        }
        const QString name = record->sceneName.isEmpty() ? record->displayName : record->sceneName;
        QString error;
        if (!document_->openRecovered(record->sceneYaml, record->baseFile, record->filePath,
                                      &error)) {
            report(tr("Cannot recover %1").arg(name),
                   tr("The recovered scene does not load:\n%1\n\n%2").arg(error, kept));
            return false;
        }
        // This editor's own recovery file holds the scene before the old one goes.
        autosave_->writeIfChanged();
        orphan.discard();
        QString message =
            tr("Recovered %1 as written at %2")
                .arg(name, QLocale().toString(record->written.toLocalTime(), QLocale::ShortFormat));
        if (record->time > 0) {
            recoveryBake_ = timeline_->startBake(record->time, quiet);
            message += tr("; simulating it again from 0 s to t = %1 s, where it was")
                           .arg(record->time, 0, 'f', 3);
        }
        std::fprintf(stderr, "weft-editor: %s\n", qPrintable(message));
        statusBar()->showMessage(message, 15000);
        return true;
    }
    return false;
}

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(kRecentKey).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles) files.removeLast();
    settings.setValue(kRecentKey, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = QSettings().value(kRecentKey).toStringList();
    for (const QString& path : files)
        recentMenu_
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path] {
                            if (maybeSave()) openFile(path);
                        })
            ->setToolTip(path);
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::showError(const QString& title, const QString& message) {
    // Also on stderr, for a user who started the editor from a terminal.
    std::fprintf(stderr, "weft-editor: %s\n%s\n", qPrintable(title), qPrintable(message));
    QMessageBox box(QMessageBox::Critical, title, title, QMessageBox::Ok, this);
    box.setInformativeText(message.section('\n', 0, 5));
    box.setDetailedText(message);
    box.exec();
}

void MainWindow::onSimulationFailed(const QString& message, const QString& componentType) {
    // A component to blame (it threw, or its force was not finite) is a plugin's fault and
    // names its file; otherwise the state diverged, which the step size usually explains.
    const bool blamed = !componentType.isEmpty();
    const SimulationError error(message.toStdString(), componentType.toStdString());
    QMessageBox box(QMessageBox::Warning, tr("Simulation stopped"),
                    blamed ? tr("A component failed and the simulation was paused.")
                           : tr("The simulation became unstable and was paused."),
                    QMessageBox::Reset | QMessageBox::Close, this);
    box.setInformativeText(
        QString::fromStdString(stepFailureText(error, document_->registry())) +
        (blamed ? QString()
                : tr("\n\nA smaller time step (integrator dt) or softer springs usually help.")));
    if (box.exec() == QMessageBox::Reset) document_->controller().reset();
}

void MainWindow::showPlugins() {
    PluginsDialog dialog(*document_, *watcher_, this);
    connect(&dialog, &PluginsDialog::pluginReloaded, this, &MainWindow::onPluginReloaded);
    pluginsDialog_ = &dialog;
    dialog.exec();
    pluginsDialog_ = nullptr;
}

void MainWindow::onPluginReloaded(const QString& file, const PluginReloadReport& report) {
    std::fprintf(stderr, "weft-editor: %s\n", qPrintable(report.message));
    for (const QString& note : report.notes) std::fprintf(stderr, "  %s\n", qPrintable(note));
    const QString line =
        report.notes.isEmpty() ? report.message : report.message + " " + report.notes.front();
    statusBar()->showMessage(line, report.loaded ? 6000 : 15000);
    if (report.loaded || pluginsDialog_) return;
    // Not modal: the scene keeps running its old build behind it, and a watched rebuild
    // that fails again updates the same box.
    if (!reloadFailure_) {
        reloadFailure_ = new QMessageBox(QMessageBox::Warning, tr("Plugin not reloaded"), QString(),
                                         QMessageBox::Ok, this);
        reloadFailure_->setModal(false);
    }
    reloadFailure_->setText(tr("%1 was not reloaded.").arg(QFileInfo(file).fileName()));
    reloadFailure_->setInformativeText(report.message);
    reloadFailure_->show();
}

}  // namespace weft::editor
