#pragma once
// Undo for a live reload (EditorDocument::reloadPlugin): puts the new build's instances in
// place of the old build's, at the same places in the scene; undo puts the old ones back.
//
// Why a command rather than an edit outside the history: the commands below it on the stack
// point at the old instances (a parameter edit, an enable switch). This command keeps those
// instances alive, and undoing it puts them back in the scene before any of those commands
// runs again. The old build's library stays loaded as long as the command holds them.

#include <weft/Component.h>

#include <QString>
#include <QUndoCommand>
#include <memory>
#include <vector>

namespace weft {
struct Cloth;
}

namespace weft::editor {

class EditorDocument;

// attach() with the cloth's particle state put back as it was: a reload swaps code, not the
// state, yet attaching may pin particles (and stop them) or free them.
void attachKeepingParticles(Component& component, Cloth& cloth);

class ReloadComponentsCommand : public QUndoCommand {
public:
    struct Swap {
        std::shared_ptr<Component> before;  // the old build's instance
        std::shared_ptr<Component> after;   // the new build's
    };
    ReloadComponentsCommand(EditorDocument& document, const QString& fileName,
                            std::vector<Swap> swaps);
    void undo() override;
    void redo() override;

private:
    void exchange(bool toNewBuild);
    EditorDocument& document_;
    std::vector<Swap> swaps_;
};

}  // namespace weft::editor
