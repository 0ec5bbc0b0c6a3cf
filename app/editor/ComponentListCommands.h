#pragma once
// Undo for changes to the scene's component lists: add, remove, move, enable.

#include "OrphanedReferences.h"

#include <weft/Component.h>

#include <QUndoCommand>
#include <memory>

namespace weft::editor {

class EditorDocument;

// Adds a component (replacing the integrator when it is one). Undo takes it out again.
class AddComponentCommand : public QUndoCommand {
public:
    AddComponentCommand(EditorDocument& document, std::shared_ptr<Component> component);
    void undo() override;
    void redo() override;

private:
    EditorDocument& document_;
    std::shared_ptr<Component> component_;
    std::shared_ptr<Component> replaced_;  // the integrator it replaced
    OrphanedReferences orphans_;           // the replaced integrator's events and tracks
};

class RemoveComponentCommand : public QUndoCommand {
public:
    RemoveComponentCommand(EditorDocument& document, std::shared_ptr<Component> component);
    void undo() override;
    void redo() override;

private:
    EditorDocument& document_;
    std::shared_ptr<Component> component_;
    int index_ = -1;
    OrphanedReferences orphans_;  // its events and tracks, while it is out
};

class MoveComponentCommand : public QUndoCommand {
public:
    MoveComponentCommand(EditorDocument& document, std::shared_ptr<Component> component, int from,
                         int to);
    void undo() override;
    void redo() override;

private:
    void moveTo(int index);
    EditorDocument& document_;
    std::shared_ptr<Component> component_;
    int from_, to_;
};

class SetEnabledCommand : public QUndoCommand {
public:
    SetEnabledCommand(EditorDocument& document, Component& component, bool enabled);
    void undo() override;
    void redo() override;

private:
    void apply(bool enabled);
    EditorDocument& document_;
    Component& component_;
    bool enabled_;
};

}  // namespace weft::editor
