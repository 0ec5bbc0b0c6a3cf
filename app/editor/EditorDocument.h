#pragma once
// The scene being edited: its file, its undo history, and the simulation running it.
//
// Every change a user makes — a parameter, a component added, removed, moved, enabled, a
// pin — goes through one of the edit functions below, which push a QUndoCommand; the
// commands change the scene inside SimulationController::locked(), between two steps.
// Opening or saving that fails returns the reason and leaves the current scene and files
// as they were.

#include "SimulationController.h"

#include <weft/Pinning.h>
#include <weft/Registry.h>
#include <weft/Roles.h>
#include <weft/Scene.h>

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace weft::editor {

// What EditorDocument::reloadPlugin() did, for the status bar and the Plugins window.
struct PluginReloadReport {
    bool loaded = false;  // the registry took the new build; false: the old one stays in use
    QString message;      // one sentence: what was replaced, or why the build was refused
    int replaced = 0;     // components of the scene that now run the new build
    QStringList notes;    // values that did not carry over, components left on the old build
};

class EditorDocument : public QObject {
    Q_OBJECT
public:
    explicit EditorDocument(Registry& registry, QObject* parent = nullptr);
    ~EditorDocument() override;

    Registry& registry() const { return registry_; }
    SimulationController& controller() { return controller_; }
    QUndoStack& undoStack() { return undoStack_; }

    // Files. On failure: false, *error says why (every diagnostic, file:line:column), and
    // nothing changed.
    bool open(const QString& path, QString* error);
    // A preset from scenes/ as a new, untitled scene.
    bool newFromPreset(const QString& path, QString* error);
    // File > New: the default scene (DefaultScene.h), untitled.
    bool newScene(QString* error);
    // A scene recovered from the editor's recovery file (MainWindow::offerRecovery): the
    // scene's text as Save writes it, the file its relative paths resolve against, and the
    // scene's own file (empty for an untitled scene), which Save writes to. It opens modified,
    // since it holds what that file does not.
    bool openRecovered(const std::string& sceneYaml, const QString& baseFile,
                       const QString& filePath, QString* error);
    bool save(QString* error);  // to filePath(); false with an error when untitled
    bool saveAs(const QString& path, QString* error);
    QString filePath() const { return filePath_; }  // empty while untitled
    QString displayName() const;                    // file name, or "Untitled"
    bool isModified() const { return recovered_ || !undoStack_.isClean(); }
    // Warnings about the current cloth: what the builder worked around (triangles without
    // area dropped, non-manifold edges), each as file:line:column: message. A scene that
    // opens with notes is sound; the window shows them.
    QStringList buildNotes() const;
    bool hasScene() const { return scene_ != nullptr; }

    // The scene; read and change it only inside controller().locked().
    Scene& scene() const { return *scene_; }

    // Edits, each one undoable.
    // False (with *error) when the value is refused by the parameter or by the cloth
    // (attach); the old value stays.
    bool setParameter(Component& component, const std::string& name, const ParamValue& value,
                      QString* error = nullptr);
    // Adds a new component of that type (with its defaults) at the end of its kind's list;
    // returns it, or nullptr with *error set when the type cannot be created or attached.
    Component* addComponent(const std::string& type, QString* error = nullptr);
    void removeComponent(Component& component);
    // Moves a component within its kind's list by delta places (clamped).
    void moveComponent(Component& component, int delta);
    void setEnabled(Component& component, bool enabled);
    // Pins or unpins a vertex through the scene's components that take the Pinning role:
    // unpinning goes to the one that holds the vertex, pinning to the first of them (one is
    // added when the scene has none: pinningType()).
    bool setVertexPinned(Index vertex, bool pinned, QString* error = nullptr);
    // The scene's components with the Pinning role, in scene order; those holding `vertex`
    // first when one is given.
    std::vector<WithRole<Pinning>> pinningComponents(std::optional<Index> holding = {}) const;
    // The constraint type added to pin a vertex in a scene without pins: the first type, by
    // name, whose components take the Pinning role, the standard plugins' before others.
    // Empty when no loaded plugin has one.
    std::string pinningType() const;
    // Runs an edit through a component's Pinning role now, between two steps (not undoable
    // by itself, like an action). False with *error when the component refused it.
    using PinEdit = std::function<void(Pinning& pins, Cloth& cloth, double time)>;
    bool editPins(Component& component, const PinEdit& edit, QString* error = nullptr);

    // Changes the cloth's description (the cloth panel), one undoable step: the cloth is
    // built anew from it, every component is attached to it, and the simulation starts again
    // at 0 s. A pin whose vertex the new cloth does not have is dropped, and *notes says so;
    // the other pins stay. False with *error when the description does not build (a missing
    // mesh file, too large a grid) or a component refuses the new cloth; then nothing
    // changed.
    bool setCloth(const ClothSpec& cloth, QString* error = nullptr, QStringList* notes = nullptr);
    // The cloth's description now.
    ClothSpec cloth() const;

    // Runs an action now. Its effect on the running state is not undoable (like the report's
    // keys); what it changed of the component's parameters, which the file saves (pins.pin's
    // vertex), is one undo step. Throws nothing; false with *error when the action refused.
    bool invokeAction(Component& component, const std::string& action, const ActionArgs& args,
                      QString* error = nullptr);

    // Live reload: loads the current build of a plugin file (Registry::reloadFile) and puts
    // new instances of it in place of the scene's components from that file, between two
    // steps, at the same places, with their names, enabled states and parameter values
    // (recreateComponent). The cloth goes on from where it was: positions, velocities, pins
    // and time are those before the reload. A refused build changes nothing; the report
    // says why. The swap is one undoable command (ReloadComponentsCommand says why).
    PluginReloadReport reloadPlugin(const QString& file);

    // Used by the undo commands: apply a change and tell the views.
    void notifyParameterChanged(Component& component, const std::string& name);
    void notifyComponentsChanged();
    void notifyComponentReplaced(Component& before, Component& after);
    void notifyClothChanged();
    void notifyClothRefused(const QString& message);

Q_SIGNALS:
    void sceneReplaced();  // a new scene: views rebuild everything
    void componentsChanged();
    void parameterChanged(weft::Component* component, const QString& name);
    // `after` took the place of `before` (a reload); sent before componentsChanged, so that
    // a view can follow its selection to the new instance.
    void componentReplaced(weft::Component* before, weft::Component* after);
    void fileStateChanged();  // path or modified flag
    // The cloth was built anew from a changed description (an edit, its undo or redo).
    void clothChanged();
    // An undo or redo of a cloth edit could not build its cloth (a file it names is gone);
    // the cloth stayed as it was.
    void clothRefused(const QString& message);

private:
    // Runs a change of the component on the running cloth between two steps, then shows it;
    // false with *error when the component refused (a ParameterError).
    bool changeRunningState(Component& component,
                            const std::function<void(Cloth& cloth, double time)>& change,
                            QString* error);
    bool replaceScene(std::shared_ptr<Scene> scene, const QString& path, QString* error);

    Registry& registry_;
    SimulationController controller_;
    QUndoStack undoStack_;
    std::shared_ptr<Scene> scene_;
    QString filePath_;
    // A recovered scene differs from its file (if it has one) until it is saved, whatever
    // the undo stack says.
    bool recovered_ = false;
};

}  // namespace weft::editor

Q_DECLARE_METATYPE(weft::editor::PluginReloadReport)
