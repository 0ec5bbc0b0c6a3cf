#include "ActionParametersCommand.h"

#include "EditorDocument.h"

namespace weft::editor {

ActionParametersCommand::ActionParametersCommand(EditorDocument& document, ParameterSnapshot before,
                                                 ParameterSnapshot after, const QString& text)
    : document_(document), before_(std::move(before)), after_(std::move(after)) {
    setText(text);
}

void ActionParametersCommand::apply(const ParameterSnapshot& values) {
    SimulationController& controller = document_.controller();
    controller.locked([&] {
        values.restore();
        values.component->attach(controller.simulation().cloth());
    });
    controller.discardFuture();
    document_.notifyParameterChanged(*values.component, std::string());
}

void ActionParametersCommand::undo() { apply(before_); }

void ActionParametersCommand::redo() {
    if (applied_) {
        applied_ = false;
        return;
    }
    apply(after_);
}

}  // namespace weft::editor
