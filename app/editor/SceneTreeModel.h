#pragma once
// The scene as a tree: the cloth's row first (its panel edits the cloth's description), then
// four group rows (Integrator, Forces, Colliders, Constraints), each with the components of
// that kind in the scene's order. Column 0 shows the name and a check box that enables or
// disables the component; column 1 its type (for the cloth: the grid's size or the mesh file).
//
// The model keeps a snapshot of names, types and enabled states, taken inside locked() when
// the document reports a change, so that painting never waits for the simulation.

#include <weft/ClothSpec.h>
#include <weft/Component.h>

#include <QAbstractItemModel>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace weft::editor {

class EditorDocument;

class SceneTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { NameColumn, TypeColumn, ColumnCount };

    // The groups in the order of the tree (and of Scene::components()).
    static constexpr std::array<ComponentKind, 4> kGroupKinds = {ComponentKind::Integrator,
                                                                 ComponentKind::Force,
                                                                 ComponentKind::Collider,
                                                                 ComponentKind::Constraint};
    static QString groupTitle(ComponentKind kind);  // "Forces", from componentKindListKey

    explicit SceneTreeModel(EditorDocument& document, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    QModelIndex clothIndex(int column = NameColumn) const;
    bool isCloth(const QModelIndex& index) const;
    // "grid 32 × 32", or the mesh file's name: the cloth row's second column.
    static QString clothSourceText(const ClothSpec& cloth);

    // nullptr for a group row, the cloth's row or an invalid index.
    Component* componentAt(const QModelIndex& index) const;
    // Invalid when the component is not in the scene.
    QModelIndex indexOf(const Component* component, int column = NameColumn) const;
    QModelIndex groupIndex(ComponentKind kind) const;
    // The kind of a group row, or of a component row's group; none for the cloth's row.
    std::optional<ComponentKind> kindAt(const QModelIndex& index) const;

    // Takes a new snapshot of the scene. When the same components are listed in the same
    // order (an enable toggled) the rows are updated in place, keeping selection and
    // expansion; otherwise, or when forced (a new scene may reuse addresses), the model resets.
    void reload(bool forceReset = false);

private:
    struct Row {
        Component* component = nullptr;
        QString name, type, description;
        bool enabled = true;
    };
    const Row* rowAt(const QModelIndex& index) const;

    EditorDocument& document_;
    std::array<std::vector<Row>, 4> groups_;
    QString clothSource_;
};

}  // namespace weft::editor
