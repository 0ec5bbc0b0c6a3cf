#pragma once
// Undo for a parameter edit. Consecutive edits of the same parameter merge into one
// (a slider drag is one undo step).

#include <weft/Parameter.h>

#include <QUndoCommand>
#include <filesystem>
#include <string>

namespace weft {
class Component;
}

namespace weft::editor {

class EditorDocument;

class SetParameterCommand : public QUndoCommand {
public:
    // The change is already applied when the command is pushed (so that a refused value
    // never reaches the stack); the first redo() does nothing.
    SetParameterCommand(EditorDocument& document, Component& component, std::string name,
                        ParamValue before, ParamValue after);

    void undo() override;
    void redo() override;
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const ParamValue& value);

    EditorDocument& document_;
    Component& component_;
    std::string name_;
    ParamValue before_, after_;
    // The scene's folder that a file parameter's relative values are written against: the
    // scene may have been saved elsewhere since (apply rebases them).
    std::filesystem::path directory_;
    bool applied_ = true;
};

}  // namespace weft::editor
