#include "SetParameterCommand.h"

#include "EditorDocument.h"
#include "RebasePath.h"

namespace weft::editor {

SetParameterCommand::SetParameterCommand(EditorDocument& document, Component& component,
                                         std::string name, ParamValue before, ParamValue after)
    : document_(document),
      component_(component),
      name_(std::move(name)),
      before_(std::move(before)),
      after_(std::move(after)),
      directory_(document.controller().locked([&] { return document.scene().baseDirectory(); })) {
    setText(QString("Set %1.%2")
                .arg(QString::fromStdString(component.name()), QString::fromStdString(name_)));
}

void SetParameterCommand::apply(const ParamValue& value) {
    SimulationController& controller = document_.controller();
    controller.locked([&] {
        const Parameter* parameter = component_.params().find(name_);
        if (parameter && parameter->spec.type == ParamType::File &&
            std::holds_alternative<std::string>(value))
            component_.params().set(name_, rebasePath(std::get<std::string>(value), directory_,
                                                      controller.scene().baseDirectory()));
        else
            component_.params().set(name_, value);
        // Values that attach() reads (pinned vertices, a normal) take effect on the cloth.
        component_.attach(controller.simulation().cloth());
    });
    document_.notifyParameterChanged(component_, name_);
}

void SetParameterCommand::undo() { apply(before_); }

void SetParameterCommand::redo() {
    if (applied_) {
        applied_ = false;
        return;
    }
    apply(after_);
}

bool SetParameterCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const SetParameterCommand*>(other);
    if (!next || &next->component_ != &component_ || next->name_ != name_ ||
        next->directory_ != directory_)
        return false;
    after_ = next->after_;
    return true;
}

}  // namespace weft::editor
