#pragma once
// Undo for pinning or unpinning a vertex through a component's Pinning role.

#include <weft/Types.h>

#include <QUndoCommand>

namespace weft {
class Component;
}

namespace weft::editor {

class EditorDocument;

class PinVertexCommand : public QUndoCommand {
public:
    // pins takes the Pinning role; redo() pins or unpins through it.
    PinVertexCommand(EditorDocument& document, Component& pins, Index vertex, bool pinned);
    void undo() override;
    void redo() override;

private:
    void apply(bool pinned);
    EditorDocument& document_;
    Component& pins_;
    Index vertex_;
    bool pinned_;
};

}  // namespace weft::editor
