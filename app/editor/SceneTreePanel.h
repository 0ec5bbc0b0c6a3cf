#pragma once
// The scene tree (the cloth, then the components) with its edit buttons: add a component of any
// kind (a submenu per kind, the selected row's first; the registry's types, each with its
// description), remove, move up, move down. The check box of a row enables or disables the
// component. Every edit goes through the document, so each one is undoable.

#include <weft/Component.h>

#include <QWidget>
#include <optional>

class QAction;
class QMenu;
class QToolButton;
class QTreeView;

namespace weft::editor {

class EditorDocument;
class SceneTreeModel;

class SceneTreePanel : public QWidget {
    Q_OBJECT
public:
    explicit SceneTreePanel(EditorDocument& document, QWidget* parent = nullptr);

    QTreeView* view() const { return view_; }
    SceneTreeModel* model() const { return model_; }
    // The types that Add offers: a submenu per kind (the selected row's kind first), rebuilt
    // by this call. Each type's action's data() is the type name.
    QMenu* addMenu();
    QAction* removeAction() const { return remove_; }
    QAction* moveUpAction() const { return moveUp_; }
    QAction* moveDownAction() const { return moveDown_; }

    Component* selectedComponent() const;
    void selectComponent(Component* component);
    bool isClothSelected() const;
    void selectCloth();

    // Adds a component of that type through the document; an error is shown in a message
    // box. Returns the new component (selected), or nullptr.
    Component* addComponent(const QString& type);

Q_SIGNALS:
    void componentSelected(weft::Component* component);  // nullptr: nothing, a group, the cloth
    void clothSelected(bool selected);                    // the cloth's row, or no longer

private:
    void rebuildAddMenu();
    std::optional<ComponentKind> selectedKind() const;
    void updateActions();
    void onSelectionChanged();
    void restoreSelection();
    void removeSelected();
    void moveSelected(int delta);

    EditorDocument& document_;
    SceneTreeModel* model_ = nullptr;
    QTreeView* view_ = nullptr;
    QMenu* addMenu_ = nullptr;
    QToolButton* addButton_ = nullptr;
    QAction* remove_ = nullptr;
    QAction* moveUp_ = nullptr;
    QAction* moveDown_ = nullptr;
    // Kept across model resets (an add, a move, an undo) to select the same component again.
    Component* selected_ = nullptr;
    bool clothSelected_ = false;
    bool restoring_ = false;
};

}  // namespace weft::editor
