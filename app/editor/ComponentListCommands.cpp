#include "ComponentListCommands.h"

#include "EditorDocument.h"

namespace weft::editor {

namespace {
QString label(const char* verb, const Component& component) {
    return QString("%1 %2").arg(verb, QString::fromStdString(component.name()));
}
}  // namespace

AddComponentCommand::AddComponentCommand(EditorDocument& document,
                                         std::shared_ptr<Component> component)
    : document_(document), component_(std::move(component)) {
    setText(label("Add", *component_));
}

void AddComponentCommand::redo() {
    SimulationController& controller = document_.controller();
    controller.locked([&] {
        component_->attach(controller.simulation().cloth());
        replaced_ = controller.scene().insert(component_);
        orphans_ = OrphanedReferences::takeFrom(controller.scene());
    });
    document_.notifyComponentsChanged();
}

void AddComponentCommand::undo() {
    SimulationController& controller = document_.controller();
    controller.locked([&] {
        controller.scene().remove(*component_);
        if (replaced_) {
            replaced_->attach(controller.simulation().cloth());
            controller.scene().insert(replaced_);
            replaced_.reset();
        }
        orphans_.restoreTo(controller.scene());
    });
    document_.notifyComponentsChanged();
}

RemoveComponentCommand::RemoveComponentCommand(EditorDocument& document,
                                               std::shared_ptr<Component> component)
    : document_(document), component_(std::move(component)) {
    setText(label("Remove", *component_));
}

void RemoveComponentCommand::redo() {
    document_.controller().locked([&] {
        Scene& scene = document_.controller().scene();
        index_ = scene.remove(*component_);
        orphans_ = OrphanedReferences::takeFrom(scene);
    });
    document_.notifyComponentsChanged();
}

void RemoveComponentCommand::undo() {
    SimulationController& controller = document_.controller();
    controller.locked([&] {
        // The cloth may have changed since (a reset, a tear): attach to it as it is now.
        component_->attach(controller.simulation().cloth());
        controller.scene().insert(component_, index_);
        orphans_.restoreTo(controller.scene());
    });
    document_.notifyComponentsChanged();
}

MoveComponentCommand::MoveComponentCommand(EditorDocument& document,
                                           std::shared_ptr<Component> component, int from, int to)
    : document_(document), component_(std::move(component)), from_(from), to_(to) {
    setText(label("Move", *component_));
}

void MoveComponentCommand::moveTo(int index) {
    document_.controller().locked([&] {
        Scene& scene = document_.controller().scene();
        scene.remove(*component_);
        scene.insert(component_, index);
    });
    document_.notifyComponentsChanged();
}

void MoveComponentCommand::redo() { moveTo(to_); }
void MoveComponentCommand::undo() { moveTo(from_); }

SetEnabledCommand::SetEnabledCommand(EditorDocument& document, Component& component, bool enabled)
    : document_(document), component_(component), enabled_(enabled) {
    setText(label(enabled ? "Enable" : "Disable", component));
}

void SetEnabledCommand::apply(bool enabled) {
    document_.controller().locked([&] { component_.setEnabled(enabled); });
    document_.notifyComponentsChanged();
}

void SetEnabledCommand::redo() { apply(enabled_); }
void SetEnabledCommand::undo() { apply(!enabled_); }

}  // namespace weft::editor
