#include "SetClothCommand.h"

#include "EditorDocument.h"
#include "RebasePath.h"

#include <weft/Component.h>
#include <weft/Scene.h>

namespace weft::editor {

ParameterSnapshot ParameterSnapshot::of(Component& component) {
    ParameterSnapshot snapshot;
    snapshot.component = &component;
    for (const Parameter& p : component.params().all())
        snapshot.values.emplace_back(p.spec.name, p.get());
    return snapshot;
}

void ParameterSnapshot::restore() const {
    for (const auto& [name, value] : values)
        if (component->params().get(name) != value) component->params().set(name, value);
}

void ClothState::applyTo(Scene& scene) const {
    scene.cloth = cloth;
    scene.cloth.mesh = rebasePath(cloth.mesh, directory, scene.baseDirectory());
    scene.cloth.texture = rebasePath(cloth.texture, directory, scene.baseDirectory());
    for (const ParameterSnapshot& snapshot : pins) snapshot.restore();
}

SetClothCommand::SetClothCommand(EditorDocument& document, ClothState before, ClothState after,
                                 const QString& text)
    : document_(document), before_(std::move(before)), after_(std::move(after)) {
    setText(text);
}

void SetClothCommand::apply(const ClothState& state, const ClothState& other) {
    try {
        document_.controller().rebuildCloth([&](Scene& scene) { state.applyTo(scene); },
                                            [&](Scene& scene) { other.applyTo(scene); });
    } catch (const std::exception& e) {
        // The description built before; it no longer does when a file it names changed on
        // disk since. The cloth stays as it is, and the window says why.
        document_.notifyClothRefused(QString::fromStdString(e.what()));
        return;
    }
    document_.notifyClothChanged();
}

void SetClothCommand::undo() { apply(before_, after_); }

void SetClothCommand::redo() {
    if (applied_) {
        applied_ = false;
        return;
    }
    apply(after_, before_);
}

}  // namespace weft::editor
