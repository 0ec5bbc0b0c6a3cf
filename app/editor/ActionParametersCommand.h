#pragma once
// Undo for what an action changed in a component's parameters (pins.pin adds its vertex to
// `vertices`): those are the scene, which the file saves, so the undo history must account
// for them. The running state the action changed (positions, velocities) stays, as the
// report's keys leave it; undo and redo put the parameters back and attach the component to
// the cloth again, so that pins follow them.

#include "SetClothCommand.h"

#include <QUndoCommand>

namespace weft::editor {

class EditorDocument;

class ActionParametersCommand : public QUndoCommand {
public:
    // The action has run when the command is pushed; the first redo() does nothing.
    ActionParametersCommand(EditorDocument& document, ParameterSnapshot before,
                            ParameterSnapshot after, const QString& text);
    void undo() override;
    void redo() override;

private:
    void apply(const ParameterSnapshot& values);

    EditorDocument& document_;
    ParameterSnapshot before_, after_;
    bool applied_ = true;
};

}  // namespace weft::editor
