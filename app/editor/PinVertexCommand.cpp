#include "PinVertexCommand.h"

#include "EditorDocument.h"

namespace weft::editor {

PinVertexCommand::PinVertexCommand(EditorDocument& document, Component& pins, Index vertex,
                                   bool pinned)
    : document_(document), pins_(pins), vertex_(vertex), pinned_(pinned) {
    setText(QString("%1 vertex %2").arg(pinned ? "Pin" : "Unpin").arg(vertex));
}

void PinVertexCommand::apply(bool pinned, const ParameterSnapshot* parameters) {
    // The running cloth. A vertex the component no longer holds (released) is refused by
    // the role, which then changes nothing.
    document_.editPins(pins_, [&](Pinning& pins, Cloth& cloth, double) {
        if (pinned)
            pins.pin(cloth, vertex_);
        else
            pins.unpin(cloth, vertex_);
    });
    if (!parameters) return;
    document_.controller().locked([&] { parameters->restore(); });
    document_.notifyParameterChanged(pins_, std::string());
}

void PinVertexCommand::redo() {
    if (done_) {
        apply(pinned_, &after_);
        return;
    }
    before_ = document_.controller().locked([&] { return ParameterSnapshot::of(pins_); });
    apply(pinned_, nullptr);
    after_ = document_.controller().locked([&] { return ParameterSnapshot::of(pins_); });
    done_ = true;
}

void PinVertexCommand::undo() { apply(!pinned_, &before_); }

}  // namespace weft::editor
