#pragma once
// Undo for pinning or unpinning a vertex through a `pins` constraint's pin/unpin actions.

#include <weft/Types.h>

#include <QUndoCommand>

namespace weft {
class Component;
}

namespace weft::editor {

class EditorDocument;

class PinVertexCommand : public QUndoCommand {
public:
    // alreadyApplied: the document made the change while finding which constraint holds the
    // vertex; the first redo() then does nothing.
    PinVertexCommand(EditorDocument& document, Component& pins, Index vertex, bool pinned,
                     bool alreadyApplied = false);
    void undo() override;
    void redo() override;

private:
    void apply(bool pinned);
    EditorDocument& document_;
    Component& pins_;
    Index vertex_;
    bool pinned_;
    bool skipRedo_;
};

}  // namespace weft::editor
