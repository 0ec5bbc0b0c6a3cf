#include "PinVertexCommand.h"

#include "EditorDocument.h"

namespace weft::editor {

PinVertexCommand::PinVertexCommand(EditorDocument& document, Component& pins, Index vertex, bool pinned,
                                   bool alreadyApplied)
    : document_(document), pins_(pins), vertex_(vertex), pinned_(pinned), skipRedo_(alreadyApplied) {
    setText(QString("%1 vertex %2").arg(pinned ? "Pin" : "Unpin").arg(vertex));
}

void PinVertexCommand::apply(bool pinned) {
    QString error;
    document_.invokeAction(pins_, pinned ? "pin" : "unpin", {{"vertex", std::int64_t(vertex_)}}, &error);
}

void PinVertexCommand::redo() {
    if (skipRedo_) {
        skipRedo_ = false;
        return;
    }
    apply(pinned_);
}
void PinVertexCommand::undo() { apply(!pinned_); }

}  // namespace weft::editor
