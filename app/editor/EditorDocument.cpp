#include "EditorDocument.h"

#include "ActionParametersCommand.h"
#include "ComponentListCommands.h"
#include "DefaultScene.h"
#include "PinVertexCommand.h"
#include "RebasePath.h"
#include "ReloadComponentsCommand.h"
#include "SetClothCommand.h"
#include "SetParameterCommand.h"

#include <weft/ClothBuilder.h>
#include <weft/RecreateComponent.h>
#include <weft/Roles.h>
#include <weft/SceneIO.h>

#include <QFileInfo>
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <new>
#include <tuple>

namespace weft::editor {

EditorDocument::EditorDocument(Registry& registry, QObject* parent)
    : QObject(parent), registry_(registry) {
    connect(&undoStack_, &QUndoStack::cleanChanged, this, [this] { Q_EMIT fileStateChanged(); });
    // An edit, its undo or its redo at a frame before the timeline's last: the simulation
    // goes on from that frame with it, and the frames that followed go.
    connect(&undoStack_, &QUndoStack::indexChanged, this, [this] { controller_.discardFuture(); });
}

EditorDocument::~EditorDocument() {
    // The undo stack, destroyed after this body, says it is clean again as it goes; the views
    // listening to this document may be half destroyed by then (a window closing).
    undoStack_.disconnect(this);
}

QString EditorDocument::displayName() const {
    return filePath_.isEmpty() ? QStringLiteral("Untitled") : QFileInfo(filePath_).fileName();
}

namespace {

QString diagnosticsText(const SceneError& e) {
    QStringList lines;
    for (const Diagnostic& d : e.diagnostics()) lines << QString::fromStdString(d.toString());
    return lines.join('\n');
}

std::shared_ptr<Scene> loadSceneFile(const QString& path, const Registry& registry,
                                     QString* error) {
    try {
        return std::make_shared<Scene>(loadScene(path.toStdString(), registry));
    } catch (const SceneError& e) {
        if (error) *error = diagnosticsText(e);
    } catch (const std::exception& e) {  // a plugin's code threw while the scene was read
        if (error) *error = path + ": " + QString::fromStdString(e.what());
    }
    return nullptr;
}

}  // namespace

bool EditorDocument::replaceScene(std::shared_ptr<Scene> scene, const QString& path,
                                  QString* error) {
    // Located in the file as `weft validate` locates them (file:line:column: message).
    auto report = [&](const Diagnostic& located) {
        if (error) *error = QString::fromStdString(located.toString());
        return false;
    };
    try {
        controller_.setScene(scene);
    } catch (const BuildError& e) {
        const char* part = scene->cloth.mesh.empty() ? "cloth" : "cloth.mesh";
        return report(locateProblem(*scene, e, part));
    } catch (const ParameterError& e) {
        return report(locateProblem(*scene, e, "cloth"));
    } catch (const std::bad_alloc&) {
        return report(locateAt(*scene, "cloth", "cloth: not enough memory to build the cloth"));
    } catch (const std::exception& e) {
        return report(locateProblem(*scene, e, "cloth"));
    }
    scene_ = std::move(scene);
    filePath_ = path;
    recovered_ = false;
    undoStack_.clear();
    undoStack_.setClean();
    Q_EMIT sceneReplaced();
    Q_EMIT fileStateChanged();
    return true;
}

QStringList EditorDocument::buildNotes() const {
    if (!scene_) return {};
    return controller_.locked([&] {
        QStringList notes;
        const char* part = scene_->cloth.mesh.empty() ? "cloth" : "cloth.mesh";
        for (const std::string& note : controller_.simulation().buildNotes())
            notes << QString::fromStdString(locateAt(*scene_, part, note).toString());
        return notes;
    });
}

bool EditorDocument::open(const QString& path, QString* error) {
    auto scene = loadSceneFile(path, registry_, error);
    return scene && replaceScene(std::move(scene), QFileInfo(path).absoluteFilePath(), error);
}

bool EditorDocument::newFromPreset(const QString& path, QString* error) {
    auto scene = loadSceneFile(path, registry_, error);
    // Untitled, but relative mesh and texture paths still resolve against the preset's folder
    // (scene->file) until the scene is saved somewhere.
    return scene && replaceScene(std::move(scene), QString(), error);
}

bool EditorDocument::newScene(QString* error) {
    std::shared_ptr<Scene> scene;
    try {
        scene = std::make_shared<Scene>(parseScene(defaultSceneYaml(), "untitled.yaml", registry_));
    } catch (const SceneError& e) {  // a standard plugin it needs is not loaded
        if (error) *error = diagnosticsText(e);
        return false;
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    return replaceScene(std::move(scene), QString(), error);
}

bool EditorDocument::openRecovered(const std::string& sceneYaml, const QString& baseFile,
                                   const QString& filePath, QString* error) {
    std::shared_ptr<Scene> scene;
    try {
        scene = std::make_shared<Scene>(parseScene(sceneYaml, baseFile.toStdString(), registry_));
    } catch (const SceneError& e) {
        if (error) *error = diagnosticsText(e);
        return false;
    } catch (const std::exception& e) {  // a plugin's code threw while the scene was read
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    if (!replaceScene(std::move(scene), filePath, error)) return false;
    recovered_ = true;
    Q_EMIT fileStateChanged();
    return true;
}

bool EditorDocument::save(QString* error) {
    if (filePath_.isEmpty()) {
        if (error) *error = "The scene has no file yet: use Save As.";
        return false;
    }
    return saveAs(filePath_, error);
}

bool EditorDocument::saveAs(const QString& path, QString* error) {
    if (!scene_) return false;
    const std::filesystem::path target = QFileInfo(path).absoluteFilePath().toStdString();
    try {
        controller_.locked([&] {
            const auto from = scene_->baseDirectory();
            const auto to = target.parent_path();
            ClothSpec cloth = scene_->cloth;
            cloth.mesh = rebasePath(cloth.mesh, from, to);
            cloth.texture = rebasePath(cloth.texture, from, to);
            // The components' files too (a mesh collider's), each kept to put back.
            std::vector<std::tuple<Component*, std::string, ParamValue>> files;
            for (Component* c : scene_->components())
                for (const Parameter& p : c->params().all())
                    if (p.spec.type == ParamType::File) {
                        const ParamValue value = p.get();
                        const std::string rebased =
                            rebasePath(std::get<std::string>(value), from, to);
                        if (rebased != std::get<std::string>(value))
                            files.emplace_back(c, p.spec.name, value);
                    }
            const auto rebaseFiles = [&](bool back) {
                for (const auto& [component, name, value] : files)
                    component->params().set(
                        name, back
                                  ? value
                                  : ParamValue(rebasePath(std::get<std::string>(value), from, to)));
            };
            std::swap(scene_->cloth, cloth);
            rebaseFiles(false);
            try {
                saveScene(*scene_, target);
            } catch (...) {
                std::swap(scene_->cloth, cloth);
                rebaseFiles(true);
                throw;
            }
            scene_->file = target;
            for (Component* c : scene_->components()) c->setSceneDirectory(to);
        });
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    filePath_ = QString::fromStdString(target.string());
    recovered_ = false;
    undoStack_.setClean();
    Q_EMIT fileStateChanged();
    return true;
}

bool EditorDocument::setParameter(Component& component, const std::string& name,
                                  const ParamValue& value, QString* error) {
    ParamValue before;
    try {
        controller_.locked([&] {
            before = component.params().get(name);
            component.params().set(name, value);
            try {
                component.attach(controller_.simulation().cloth());
            } catch (...) {
                // The cloth refuses the value (a vertex out of range): put the old one back.
                component.params().set(name, before);
                component.attach(controller_.simulation().cloth());
                throw;
            }
        });
    } catch (const ParameterError& e) {
        if (error) *error = QString::fromStdString(e.what());
        notifyParameterChanged(component, name);  // the views show the value kept
        return false;
    }
    undoStack_.push(new SetParameterCommand(*this, component, name, before, value));
    notifyParameterChanged(component, name);
    return true;
}

ClothSpec EditorDocument::cloth() const {
    if (!scene_) return {};
    return controller_.locked([&] { return scene_->cloth; });
}

namespace {

// Runs something that builds a cloth; false with *error saying why when it throws.
template <class Build>
bool clothBuilds(Build&& build, QString* error) {
    try {
        build();
        return true;
    } catch (const std::bad_alloc&) {
        if (error) *error = "cloth: not enough memory to build the cloth";
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
    }
    return false;
}

// The editor builds an edited cloth, its springs and the integrator's structures on the
// interface thread, and steps it while the interface waits between steps: a cloth of tens of
// millions of vertices fits the memory of a large machine yet holds the window for minutes.
// Larger cloths are for `weft run`.
constexpr std::int64_t kMostEditedVertices = std::int64_t(1) << 20;

QString tooManyVertices(const QString& what, std::int64_t vertices) {
    return QString("cloth: %1 = %2 vertices are more than the editor builds and steps "
                   "interactively (at most %3); `weft run` simulates it")
        .arg(what)
        .arg(vertices)
        .arg(kMostEditedVertices);
}

QString vertexList(const std::vector<Index>& vertices) {
    QStringList words;
    for (Index v : vertices) words << QString::number(v);
    return words.join(", ");
}

}  // namespace

bool EditorDocument::setCloth(const ClothSpec& cloth, QString* error, QStringList* notes) {
    if (!scene_) return false;
    // A grid is counted before it is built.
    if (cloth.grid) {
        const std::int64_t vertices = std::int64_t(cloth.grid->rows) * cloth.grid->cols;
        if (vertices > kMostEditedVertices) {
            if (error)
                *error = tooManyVertices(
                    QString("%1 x %2").arg(cloth.grid->rows).arg(cloth.grid->cols), vertices);
            return false;
        }
    }
    // Built once beforehand, outside the lock, for its vertex count: the pins to drop are
    // known before the scene changes. A description that does not build stops here.
    std::size_t particles = 0;
    const auto directory = controller_.locked([&] { return scene_->baseDirectory(); });
    if (!clothBuilds([&] { particles = buildCloth(cloth, directory).particleCount(); }, error))
        return false;
    if (std::int64_t(particles) > kMostEditedVertices) {
        if (error)
            *error = tooManyVertices(QString("the cloth of '%1'")
                                         .arg(QString::fromStdString(cloth.mesh)),
                                     std::int64_t(particles));
        return false;
    }

    ClothState before, after;
    QStringList dropped;
    controller_.locked([&] {
        before.cloth = scene_->cloth;
        after.cloth = cloth;
        before.directory = after.directory = scene_->baseDirectory();
        for (const WithRole<Pinning>& pins : withRole<Pinning>(scene_->components())) {
            before.pins.push_back(ParameterSnapshot::of(*pins.component));
            std::vector<Index> kept, gone;
            for (Index v : pins.role->pinnedVertices())
                (static_cast<std::size_t>(v) < particles ? kept : gone).push_back(v);
            if (gone.empty()) continue;
            // Pins by selector or group are resolved again on the new cloth; only vertices
            // that it lacks are spelled out as a list without them.
            pins.role->pinOnly(kept);
            after.pins.push_back(ParameterSnapshot::of(*pins.component));
            before.pins.back().restore();
            const QString what = gone.size() == 1
                                     ? QString("vertex %1 is not on the new cloth (%2 vertices) "
                                               "and is no longer pinned")
                                     : QString("vertices %1 are not on the new cloth (%2 "
                                               "vertices) and are no longer pinned");
            dropped << QString::fromStdString(pins.component->name()) + ": " +
                           what.arg(vertexList(gone)).arg(particles);
        }
    });
    const auto rebuild = [&] {
        controller_.rebuildCloth([&](Scene& scene) { after.applyTo(scene); },
                                 [&](Scene& scene) { before.applyTo(scene); });
    };
    if (!clothBuilds(rebuild, error)) return false;
    if (notes) *notes = dropped;
    undoStack_.push(new SetClothCommand(*this, std::move(before), std::move(after),
                                        QStringLiteral("Change the cloth")));
    notifyClothChanged();
    return true;
}

Component* EditorDocument::addComponent(const std::string& type, QString* error) {
    if (!scene_) return nullptr;
    std::shared_ptr<Component> component;
    try {
        component = registry_.create(type);
        // A name that no other component has, so that --set and events can tell them apart.
        controller_.locked([&] {
            std::string name = component->type();
            for (int k = 2; scene_->find(name); ++k)
                name = component->type() + "_" + std::to_string(k);
            if (name != component->type()) component->setName(name);
            component->attach(controller_.simulation().cloth());
        });
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return nullptr;
    }
    undoStack_.push(new AddComponentCommand(*this, component));
    return component.get();
}

void EditorDocument::removeComponent(Component& component) {
    if (component.kind() == ComponentKind::Integrator) return;  // a scene always has one
    auto shared = controller_.locked([&] { return scene_->share(component); });
    if (shared) undoStack_.push(new RemoveComponentCommand(*this, shared));
}

void EditorDocument::moveComponent(Component& component, int delta) {
    int from = -1, to = -1;
    std::shared_ptr<Component> shared;
    controller_.locked([&] {
        shared = scene_->share(component);
        from = scene_->indexOf(component);
        int count = 0;
        switch (component.kind()) {
        case ComponentKind::Integrator: count = 1; break;
        case ComponentKind::Force: count = int(scene_->forces.size()); break;
        case ComponentKind::Collider: count = int(scene_->colliders.size()); break;
        case ComponentKind::Constraint: count = int(scene_->constraints.size()); break;
        }
        to = std::clamp(from + delta, 0, std::max(0, count - 1));
    });
    if (shared && from >= 0 && to != from)
        undoStack_.push(new MoveComponentCommand(*this, shared, from, to));
}

void EditorDocument::setEnabled(Component& component, bool enabled) {
    const bool current = controller_.locked([&] { return component.enabled(); });
    if (current != enabled) undoStack_.push(new SetEnabledCommand(*this, component, enabled));
}

std::vector<WithRole<Pinning>> EditorDocument::pinningComponents(
    std::optional<Index> holding) const {
    if (!scene_) return {};
    return controller_.locked([&] {
        std::vector<WithRole<Pinning>> found = withRole<Pinning>(scene_->components());
        if (holding)
            std::stable_partition(found.begin(), found.end(), [&](const WithRole<Pinning>& p) {
                return p.role->holds(*holding);
            });
        return found;
    });
}

std::string EditorDocument::pinningType() const {
    const std::filesystem::path standard = Registry::builtinPluginDirectory();
    std::vector<const ComponentInfo*> types = registry_.components(ComponentKind::Constraint);
    std::stable_partition(types.begin(), types.end(), [&](const ComponentInfo* info) {
        std::error_code error;
        return std::filesystem::equivalent(
            std::filesystem::path(registry_.originOf(info->type)).parent_path(), standard, error);
    });
    for (const ComponentInfo* info : types) {
        try {
            const std::shared_ptr<Component> probe = registry_.create(info->type);
            if (roleOf<Pinning>(*probe)) return info->type;
        } catch (const std::exception&) {
            // A type that cannot be made is no candidate.
        }
    }
    return {};
}

bool EditorDocument::editPins(Component& component, const PinEdit& edit, QString* error) {
    Pinning* pins = roleOf<Pinning>(component);
    if (!pins) {
        if (error)
            *error =
                QString("%1 does not hold pins.").arg(QString::fromStdString(component.name()));
        return false;
    }
    return changeRunningState(
        component, [&](Cloth& cloth, double time) { edit(*pins, cloth, time); }, error);
}

bool EditorDocument::setVertexPinned(Index vertex, bool pinned, QString* error) {
    if (!scene_) return false;
    // The drag holds the particle itself; end it first so that the pin edit is the last word.
    if (controller_.draggedParticle() == vertex) controller_.endDrag();
    bool isPinned = false;
    const bool inRange = controller_.locked([&] {
        const Cloth& cloth = controller_.simulation().cloth();
        if (vertex < 0 || std::size_t(vertex) >= cloth.particleCount()) return false;
        isPinned = cloth.isPinned(vertex);
        return true;
    });
    if (!inRange) {
        if (error) *error = QString("There is no vertex %1.").arg(vertex);
        return false;
    }
    if (isPinned == pinned) return true;
    const std::vector<WithRole<Pinning>> candidates = pinningComponents(vertex);
    const QString text = QString(pinned ? "Pin vertex %1" : "Unpin vertex %1").arg(vertex);
    if (pinned) {
        undoStack_.beginMacro(text);
        Component* pins = nullptr;
        if (!candidates.empty()) {
            pins = candidates.front().component;
        } else if (const std::string type = pinningType(); !type.empty()) {
            pins = addComponent(type, error);
        } else if (error) {
            *error = QString("No loaded plugin provides pins.");
        }
        if (pins) undoStack_.push(new PinVertexCommand(*this, *pins, vertex, true));
        undoStack_.endMacro();
        return pins != nullptr;
    }
    const bool held = controller_.locked([&] {
        return !candidates.empty() && candidates.front().role->holds(vertex);
    });
    if (!held) {
        if (error) *error = QString("Vertex %1 is not held by a pinning component.").arg(vertex);
        return false;
    }
    undoStack_.push(new PinVertexCommand(*this, *candidates.front().component, vertex, false));
    return true;
}

bool EditorDocument::invokeAction(Component& component, const std::string& action,
                                  const ActionArgs& args, QString* error) {
    ParameterSnapshot before = controller_.locked([&] { return ParameterSnapshot::of(component); });
    const bool ran = changeRunningState(
        component,
        [&](Cloth& cloth, double time) {
            ActionContext context{cloth, time};
            component.invoke(action, context, args);
        },
        error);
    // What it changed of the parameters (the scene as saved) is one undo step.
    ParameterSnapshot after = controller_.locked([&] { return ParameterSnapshot::of(component); });
    if (after.values != before.values)
        undoStack_.push(new ActionParametersCommand(*this, std::move(before), std::move(after),
                                                    QString::fromStdString(component.name() + "." +
                                                                           action)));
    return ran;
}

bool EditorDocument::changeRunningState(
    Component& component, const std::function<void(Cloth& cloth, double time)>& change,
    QString* error) {
    try {
        controller_.locked([&] {
            Simulation& simulation = controller_.simulation();
            change(simulation.cloth(), simulation.time());
        });
    } catch (const ParameterError& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    controller_.discardFuture();  // publishes the frame as refresh() does
    notifyParameterChanged(component, std::string());
    return true;
}

void EditorDocument::notifyParameterChanged(Component& component, const std::string& name) {
    Q_EMIT parameterChanged(&component, QString::fromStdString(name));
}

void EditorDocument::notifyComponentsChanged() { Q_EMIT componentsChanged(); }

void EditorDocument::notifyClothChanged() { Q_EMIT clothChanged(); }

void EditorDocument::notifyClothRefused(const QString& message) { Q_EMIT clothRefused(message); }

void EditorDocument::notifyComponentReplaced(Component& before, Component& after) {
    Q_EMIT componentReplaced(&before, &after);
}

PluginReloadReport EditorDocument::reloadPlugin(const QString& file) {
    PluginReloadReport report;
    const QString fileName = QFileInfo(file).fileName();
    // Outside the lock: the simulation runs the old build meanwhile, which stays loaded.
    const PluginReloadResult result = registry_.reloadFile(file.toStdString());
    if (!result.loaded()) {
        report.message = QString("Cannot reload %1: %2: %3. The running build stays in use.")
                             .arg(fileName, QString::fromLatin1(pluginStatusName(result.status)),
                                  QString::fromStdString(result.message));
        return report;
    }
    report.loaded = true;

    std::vector<ReloadComponentsCommand::Swap> swaps;
    if (scene_) {
        controller_.locked([&] {
            const std::string origin = result.file.string();
            Cloth& cloth = controller_.simulation().cloth();
            for (Component* c : scene_->components()) {
                const QString name = QString::fromStdString(c->name());
                const auto& removed = result.removedTypes;
                if (std::find(removed.begin(), removed.end(), c->type()) != removed.end()) {
                    report.notes << QString("%1: the new build has no type %2; the old build's "
                                            "instance keeps running.")
                                        .arg(name, QString::fromStdString(c->type()));
                    continue;
                }
                if (registry_.originOf(c->type()) != origin) continue;
                try {
                    RecreatedComponent made = recreateComponent(registry_, *c);
                    // A trial on the running cloth, so that a refusal keeps the old instance.
                    attachKeepingParticles(*made.component, cloth);
                    for (const std::string& note : made.notes)
                        report.notes << QString::fromStdString(note);
                    swaps.push_back({scene_->share(*c), std::move(made.component)});
                } catch (const std::exception& e) {
                    report.notes << QString("%1: the new build refuses it (%2); the old build's "
                                            "instance keeps running.")
                                        .arg(name, QString::fromStdString(e.what()));
                }
            }
        });
    }
    report.replaced = static_cast<int>(swaps.size());
    if (!swaps.empty())
        undoStack_.push(new ReloadComponentsCommand(*this, fileName, std::move(swaps)));

    QString version;
    for (const PluginFileInfo& info : registry_.files())
        if (info.file == result.file) version = QString::fromStdString(info.version);
    report.message = QString("Reloaded %1%2: %3 component(s) replaced")
                         .arg(fileName, version.isEmpty() ? QString() : " " + version)
                         .arg(report.replaced);
    report.message +=
        report.notes.isEmpty() ? QString(".") : QString("; %1 note(s).").arg(report.notes.size());
    return report;
}

}  // namespace weft::editor
