#pragma once
// Undo for a change of the cloth's description (the cloth panel): the description and the
// parameters of the pinning components before and after, since a smaller cloth can drop pins.
// Undo and redo build the cloth again from the description they restore.

#include <weft/ClothSpec.h>
#include <weft/Parameter.h>

#include <QUndoCommand>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace weft {
class Component;
class Scene;
}  // namespace weft

namespace weft::editor {

class EditorDocument;

// The values of a component's parameters, to put back after an edit changed some of them.
struct ParameterSnapshot {
    Component* component = nullptr;
    std::vector<std::pair<std::string, ParamValue>> values;

    static ParameterSnapshot of(Component& component);
    void restore() const;  // sets the values that differ
};

// The scene's cloth part that a cloth edit changes.
struct ClothState {
    ClothSpec cloth;
    // The scene's folder that the cloth's relative paths are written against: the scene may
    // have been saved elsewhere since (applyTo rebases them).
    std::filesystem::path directory;
    std::vector<ParameterSnapshot> pins;

    void applyTo(Scene& scene) const;
};

class SetClothCommand : public QUndoCommand {
public:
    // The change is already applied when the command is pushed (so that a refused cloth never
    // reaches the stack); the first redo() does nothing.
    SetClothCommand(EditorDocument& document, ClothState before, ClothState after,
                    const QString& text);

    void undo() override;
    void redo() override;

private:
    void apply(const ClothState& state, const ClothState& other);

    EditorDocument& document_;
    ClothState before_, after_;
    bool applied_ = true;
};

}  // namespace weft::editor
