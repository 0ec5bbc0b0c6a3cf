#pragma once
// Undo for pinning or unpinning a vertex through a component's Pinning role.

#include "SetClothCommand.h"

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
    // Pins or frees the vertex in the running cloth, then, when given, sets the component's
    // parameters (the scene as saved) to what they were before or after the first redo: the
    // role's pin and unpin change its list, but not always back (a pin appends where the
    // unpin removed, an unpin after Release Pins finds nothing held), and an undone edit
    // must give the scene exactly as it was.
    void apply(bool pinned, const ParameterSnapshot* parameters);
    EditorDocument& document_;
    Component& pins_;
    Index vertex_;
    bool pinned_;
    bool done_ = false;  // redone once: the snapshots are taken
    ParameterSnapshot before_, after_;
};

}  // namespace weft::editor
