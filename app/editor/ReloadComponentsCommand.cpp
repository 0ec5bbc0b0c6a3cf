#include "ReloadComponentsCommand.h"

#include "EditorDocument.h"

#include <weft/Cloth.h>

#include <QtGlobal>

namespace weft::editor {

void attachKeepingParticles(Component& component, Cloth& cloth) {
    const std::vector<Vec3> x = cloth.x, v = cloth.v;
    const std::vector<Real> mass = cloth.mass, invMass = cloth.invMass;
    auto restore = [&] {
        cloth.x = x;
        cloth.v = v;
        cloth.mass = mass;
        cloth.invMass = invMass;
    };
    try {
        component.attach(cloth);
    } catch (...) {
        restore();
        throw;
    }
    restore();
}

ReloadComponentsCommand::ReloadComponentsCommand(EditorDocument& document, const QString& fileName,
                                                 std::vector<Swap> swaps)
    : document_(document), swaps_(std::move(swaps)) {
    setText(QString("Reload %1").arg(fileName));
}

void ReloadComponentsCommand::exchange(bool toNewBuild) {
    SimulationController& controller = document_.controller();
    std::vector<std::pair<Component*, Component*>> done;
    controller.locked([&] {
        Scene& scene = controller.scene();
        Cloth& cloth = controller.simulation().cloth();
        for (const Swap& swap : swaps_) {
            const std::shared_ptr<Component>& incoming = toNewBuild ? swap.after : swap.before;
            const std::shared_ptr<Component>& outgoing = toNewBuild ? swap.before : swap.after;
            const int index = scene.indexOf(*outgoing);
            if (index < 0) continue;
            try {
                // The cloth may have changed since the reload (a reset): attach to it as it is.
                attachKeepingParticles(*incoming, cloth);
            } catch (const std::exception& e) {
                // The scene stays sound with the instance that runs now.
                qWarning("%s: %s stays as it is: %s", qPrintable(text()), outgoing->name().c_str(),
                         e.what());
                continue;
            }
            scene.remove(*outgoing);
            scene.insert(incoming, index);
            done.emplace_back(outgoing.get(), incoming.get());
        }
    });
    for (const auto& [outgoing, incoming] : done)
        document_.notifyComponentReplaced(*outgoing, *incoming);
    document_.notifyComponentsChanged();
    // Colliders of the new build may draw another shape.
    controller.refresh();
}

void ReloadComponentsCommand::redo() { exchange(true); }
void ReloadComponentsCommand::undo() { exchange(false); }

}  // namespace weft::editor
