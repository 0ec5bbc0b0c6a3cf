#pragma once
// The editor's window: the viewport in the middle, the scene tree and the parameter panel
// docked beside it, menus for files, editing, the simulation and the view, and a status bar
// with the simulation's figures.

#include "BakeJob.h"
#include "RecoveryDialog.h"

#include <QMainWindow>
#include <QPointer>
#include <QStringList>
#include <optional>

class QAction;
class QLabel;
class QMenu;
class QMessageBox;

namespace weft {
class Component;
class Registry;
}  // namespace weft

namespace weft::editor {

class AnimationExportJob;
struct AnimationExportSettings;
class EditorDocument;
class ClothPanel;
class LoaderNotes;
class VideoRecorder;
class ParameterPanel;
class PluginsDialog;
class PluginWatcher;
class PlotsDock;
struct PluginReloadReport;
class SceneAutosave;
class SceneTreePanel;
class TimelineDock;
class Viewport;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(Registry& registry, QWidget* parent = nullptr);
    ~MainWindow() override;

    EditorDocument& document() { return *document_; }
    PluginWatcher& pluginWatcher() { return *watcher_; }
    Viewport& viewport() { return *viewport_; }
    ClothPanel& clothPanel() { return *clothPanel_; }
    TimelineDock& timeline() { return *timeline_; }
    PlotsDock& plots() { return *plots_; }
    SceneAutosave& autosave() { return *autosave_; }

    // Opens a scene file; on failure shows the message in a dialog (unless quiet) and keeps
    // the current scene. Returns whether it opened.
    bool openFile(const QString& path, bool quiet = false);
    bool newFromPreset(const QString& path, bool quiet = false);
    // File > New: the default scene (DefaultScene.h).
    bool newScene(bool quiet = false);
    // File > Export Frame as OBJ and File > Screenshot without their dialogs (FrameExport.h).
    bool exportFrame(const QString& path, bool quiet = false);
    bool saveScreenshot(const QString& path, bool quiet = false);
    VideoRecorder& videoRecorder() { return *recorder_; }
    LoaderNotes& loaderNotes() { return *notes_; }
    bool saveFile(bool quiet = false);
    bool saveFileAs(const QString& path, bool quiet = false);

    // File > Export Animation… without its dialog: starts the export on a thread of its own
    // with a progress dialog (Cancel stops it) and returns the job, whose finished() says how
    // it ended; a path that cannot take the export shows the message (unless quiet) and
    // returns null. The job deletes itself once finished.
    AnimationExportJob* startAnimationExport(const AnimationExportSettings& settings,
                                             bool quiet = false);

    // At start: offers the recovery files that editors no longer running left behind
    // (RecoverySessions.h), the most recently written first, in the Recover Scene dialog.
    // Recover opens the scene, modified, with its own file for Save (EditorDocument::
    // openRecovered), and simulates it again from 0 s to the time it had (a bake, whose
    // progress dialog can cancel it); the file goes once this editor's autosave holds the
    // scene. Discard deletes the file and offers the next; Later keeps it and the others for
    // the next start. `answer`, when given, stands in for the dialog (--recovery, tests). A
    // file that cannot be read, or whose scene does not load, is said (in a message box
    // unless quiet, and on stderr) and stays; nothing else changes. Returns whether a scene
    // was recovered.
    bool offerRecovery(std::optional<RecoveryChoice> answer = {}, bool quiet = false);
    // The bake that takes a recovered scene to its time, while it runs.
    BakeJob* recoveryBake() const { return recoveryBake_; }

    // Says on stderr and in the status bar which plugin files failed to load (the Plugins
    // window has the details).
    void reportPluginProblems();

    // The folder of preset scenes: the installed share/weft/scenes, else the source tree's.
    static QString presetDirectory();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createMenus();
    void createDocks();
    void updateTitle();
    void updateStatus();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    void showError(const QString& title, const QString& message);
    // File > Autosave Interval…
    void autosaveIntervalDialog();
    void onSimulationFailed(const QString& message, const QString& componentType);
    bool maybeSave();  // asks before unsaved changes are lost; false to cancel
    void openDialog();
    bool saveAsDialog();
    void showPlugins();
    void exportAnimationDialog();
    void createExtraMenus(QMenu* file);  // frame export, screenshot, video
    void toggleRecording(bool on);
    // The outcome of a reload (the Plugins window's or the watcher's) in the status bar; a
    // refused build that the Plugins window does not show gets a message box as well.
    void onPluginReloaded(const QString& file, const PluginReloadReport& report);

    Registry& registry_;
    EditorDocument* document_ = nullptr;
    Viewport* viewport_ = nullptr;
    SceneTreePanel* sceneTree_ = nullptr;
    ParameterPanel* parameterPanel_ = nullptr;
    ClothPanel* clothPanel_ = nullptr;
    TimelineDock* timeline_ = nullptr;
    PlotsDock* plots_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QAction* playAction_ = nullptr;
    QLabel* statusLabel_ = nullptr;
    PluginWatcher* watcher_ = nullptr;
    PluginsDialog* pluginsDialog_ = nullptr;  // while it is open
    QMessageBox* reloadFailure_ = nullptr;
    Component* reselect_ = nullptr;  // the new instance of the selected component
    LoaderNotes* notes_ = nullptr;
    VideoRecorder* recorder_ = nullptr;
    QAction* recordAction_ = nullptr;
    SceneAutosave* autosave_ = nullptr;
    QPointer<BakeJob> recoveryBake_;
};

}  // namespace weft::editor
