#include "PinVertexCommand.h"

#include "EditorDocument.h"

namespace weft::editor {

PinVertexCommand::PinVertexCommand(EditorDocument& document, Component& pins, Index vertex,
                                   bool pinned)
    : document_(document), pins_(pins), vertex_(vertex), pinned_(pinned) {
    setText(QString("%1 vertex %2").arg(pinned ? "Pin" : "Unpin").arg(vertex));
}

void PinVertexCommand::apply(bool pinned) {
    document_.editPins(pins_, [&](Pinning& pins, Cloth& cloth, double) {
        if (pinned)
            pins.pin(cloth, vertex_);
        else
            pins.unpin(cloth, vertex_);
    });
}

void PinVertexCommand::redo() { apply(pinned_); }
void PinVertexCommand::undo() { apply(!pinned_); }

}  // namespace weft::editor
