#include "SceneTreeModel.h"

#include "EditorDocument.h"

#include <QColor>
#include <QFont>
#include <filesystem>

namespace weft::editor {

namespace {

// Top-level rows (the cloth, then the four groups) carry this internal id; a component row
// carries its group's number + 1.
constexpr quintptr kGroupId = 0;
// The cloth's row comes first; group g is top-level row g + kFirstGroupRow.
constexpr int kClothRow = 0;
constexpr int kFirstGroupRow = 1;

int groupRow(ComponentKind kind) {
    for (std::size_t g = 0; g < SceneTreeModel::kGroupKinds.size(); ++g)
        if (SceneTreeModel::kGroupKinds[g] == kind) return static_cast<int>(g);
    return -1;
}

QString groupToolTip(ComponentKind kind) {
    switch (kind) {
    case ComponentKind::Integrator:
        return SceneTreeModel::tr("Advances the cloth by one step. A scene has exactly one: "
                                  "adding an integrator replaces it.");
    case ComponentKind::Force: return SceneTreeModel::tr("Forces, evaluated in this order.");
    case ComponentKind::Collider:
        return SceneTreeModel::tr("Colliders, resolved in this order after each substep.");
    case ComponentKind::Constraint:
        return SceneTreeModel::tr("Constraints, projected in this order after each substep.");
    }
    return {};
}

}  // namespace

QString SceneTreeModel::clothSourceText(const ClothSpec& cloth) {
    if (cloth.grid) return tr("grid %1 × %2").arg(cloth.grid->rows).arg(cloth.grid->cols);
    return QString::fromStdString(std::filesystem::path(cloth.mesh).filename().string());
}

QModelIndex SceneTreeModel::clothIndex(int column) const {
    return createIndex(kClothRow, column, kGroupId);
}

bool SceneTreeModel::isCloth(const QModelIndex& index) const {
    return index.isValid() && index.internalId() == kGroupId && index.row() == kClothRow;
}

QString SceneTreeModel::groupTitle(ComponentKind kind) {
    QString key = QString::fromLatin1(componentKindListKey(kind));
    if (!key.isEmpty()) key[0] = key[0].toUpper();
    return key;
}

SceneTreeModel::SceneTreeModel(EditorDocument& document, QObject* parent)
    : QAbstractItemModel(parent), document_(document) {
    connect(&document_, &EditorDocument::sceneReplaced, this, [this] { reload(true); });
    connect(&document_, &EditorDocument::componentsChanged, this, [this] { reload(false); });
    connect(&document_, &EditorDocument::clothChanged, this, [this] { reload(false); });
    reload(true);
}

void SceneTreeModel::reload(bool forceReset) {
    std::array<std::vector<Row>, 4> snapshot;
    QString clothSource;
    if (document_.hasScene()) {
        document_.controller().locked([&] {
            clothSource = clothSourceText(document_.scene().cloth);
            for (Component* c : document_.scene().components()) {
                const int g = groupRow(c->kind());
                if (g < 0) continue;
                Row row;
                row.component = c;
                row.name = QString::fromStdString(c->name());
                row.type = QString::fromStdString(c->type());
                row.enabled = c->enabled();
                snapshot[static_cast<std::size_t>(g)].push_back(row);
            }
        });
    }
    for (auto& rows : snapshot) {
        for (Row& row : rows) {
            const ComponentInfo* info = document_.registry().find(row.type.toStdString());
            if (info) row.description = QString::fromStdString(info->description);
        }
    }

    bool sameStructure = !forceReset;
    for (std::size_t g = 0; sameStructure && g < snapshot.size(); ++g) {
        if (snapshot[g].size() != groups_[g].size()) sameStructure = false;
        for (std::size_t r = 0; sameStructure && r < snapshot[g].size(); ++r)
            if (snapshot[g][r].component != groups_[g][r].component) sameStructure = false;
    }
    if (!sameStructure) {
        beginResetModel();
        groups_ = std::move(snapshot);
        clothSource_ = clothSource;
        endResetModel();
        return;
    }
    if (clothSource != clothSource_) {
        clothSource_ = clothSource;
        Q_EMIT dataChanged(clothIndex(TypeColumn), clothIndex(TypeColumn));
    }
    for (std::size_t g = 0; g < snapshot.size(); ++g) {
        for (std::size_t r = 0; r < snapshot[g].size(); ++r) {
            Row& old = groups_[g][r];
            const Row& now = snapshot[g][r];
            if (old.name == now.name && old.type == now.type && old.enabled == now.enabled)
                continue;
            old = now;
            const QModelIndex parentIndex =
                createIndex(static_cast<int>(g) + kFirstGroupRow, 0, kGroupId);
            Q_EMIT dataChanged(index(static_cast<int>(r), 0, parentIndex),
                               index(static_cast<int>(r), ColumnCount - 1, parentIndex));
        }
    }
}

const SceneTreeModel::Row* SceneTreeModel::rowAt(const QModelIndex& index) const {
    if (!index.isValid() || index.internalId() == kGroupId) return nullptr;
    const std::size_t g = static_cast<std::size_t>(index.internalId() - 1);
    if (g >= groups_.size() || index.row() < 0 ||
        static_cast<std::size_t>(index.row()) >= groups_[g].size())
        return nullptr;
    return &groups_[g][static_cast<std::size_t>(index.row())];
}

QModelIndex SceneTreeModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column >= ColumnCount) return {};
    if (!parent.isValid()) {
        if (row >= static_cast<int>(groups_.size()) + kFirstGroupRow) return {};
        return createIndex(row, column, kGroupId);
    }
    // Components and the cloth have no children.
    if (parent.internalId() != kGroupId || parent.row() < kFirstGroupRow) return {};
    const std::size_t g = static_cast<std::size_t>(parent.row() - kFirstGroupRow);
    if (g >= groups_.size() || row >= static_cast<int>(groups_[g].size())) return {};
    return createIndex(row, column, static_cast<quintptr>(g + 1));
}

QModelIndex SceneTreeModel::parent(const QModelIndex& child) const {
    if (!child.isValid() || child.internalId() == kGroupId) return {};
    return createIndex(static_cast<int>(child.internalId() - 1) + kFirstGroupRow, 0, kGroupId);
}

int SceneTreeModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid()) return static_cast<int>(groups_.size()) + kFirstGroupRow;
    if (parent.internalId() != kGroupId || parent.column() != 0 || parent.row() < kFirstGroupRow)
        return 0;
    const std::size_t g = static_cast<std::size_t>(parent.row() - kFirstGroupRow);
    return g < groups_.size() ? static_cast<int>(groups_[g].size()) : 0;
}

int SceneTreeModel::columnCount(const QModelIndex&) const { return ColumnCount; }

QVariant SceneTreeModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    if (isCloth(index)) {
        switch (role) {
        case Qt::DisplayRole:
            return index.column() == NameColumn ? tr("Cloth") : QVariant(clothSource_);
        case Qt::ToolTipRole:
            return tr("The cloth: its grid or mesh, its mass and its springs. A change builds "
                      "it anew and starts the simulation again.");
        case Qt::FontRole: {
            QFont font;
            font.setBold(true);
            return font;
        }
        default: return {};
        }
    }
    if (index.internalId() == kGroupId) {
        const int g = index.row() - kFirstGroupRow;
        if (g < 0 || g >= static_cast<int>(kGroupKinds.size())) return {};
        const ComponentKind kind = kGroupKinds[static_cast<std::size_t>(g)];
        switch (role) {
        case Qt::DisplayRole: return index.column() == NameColumn ? groupTitle(kind) : QVariant();
        case Qt::ToolTipRole: return groupToolTip(kind);
        case Qt::FontRole: {
            QFont font;
            font.setBold(true);
            return font;
        }
        default: return {};
        }
    }
    const Row* row = rowAt(index);
    if (!row) return {};
    const bool checkable = kindAt(index) != ComponentKind::Integrator;
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole: return index.column() == NameColumn ? row->name : row->type;
    case Qt::ToolTipRole:
        if (row->description.isEmpty()) return row->type;
        return QStringLiteral("%1: %2").arg(row->type, row->description);
    case Qt::CheckStateRole:
        if (index.column() == NameColumn && checkable)
            return row->enabled ? Qt::Checked : Qt::Unchecked;
        return {};
    case Qt::ForegroundRole:
        if (checkable && !row->enabled) return QColor(Qt::gray);
        return {};
    case Qt::FontRole:
        if (checkable && !row->enabled) {
            QFont font;
            font.setItalic(true);
            return font;
        }
        return {};
    default: return {};
    }
}

bool SceneTreeModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    const Row* row = rowAt(index);
    if (!row || role != Qt::CheckStateRole || index.column() != NameColumn ||
        kindAt(index) == ComponentKind::Integrator)
        return false;
    const bool enabled = value.toInt() == Qt::Checked;
    // The document's command changes the component and reports componentsChanged, which
    // updates the row through reload().
    document_.setEnabled(*row->component, enabled);
    return true;
}

Qt::ItemFlags SceneTreeModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    const Row* row = rowAt(index);
    if (row && index.column() == NameColumn && kindAt(index) != ComponentKind::Integrator)
        f |= Qt::ItemIsUserCheckable;
    return f;
}

QVariant SceneTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case NameColumn: return tr("Component");
    case TypeColumn: return tr("Type");
    default: return {};
    }
}

Component* SceneTreeModel::componentAt(const QModelIndex& index) const {
    const Row* row = rowAt(index);
    return row ? row->component : nullptr;
}

QModelIndex SceneTreeModel::indexOf(const Component* component, int column) const {
    if (!component) return {};
    for (std::size_t g = 0; g < groups_.size(); ++g)
        for (std::size_t r = 0; r < groups_[g].size(); ++r)
            if (groups_[g][r].component == component)
                return createIndex(static_cast<int>(r), column, static_cast<quintptr>(g + 1));
    return {};
}

QModelIndex SceneTreeModel::groupIndex(ComponentKind kind) const {
    const int g = groupRow(kind);
    return g < 0 ? QModelIndex() : createIndex(g + kFirstGroupRow, 0, kGroupId);
}

std::optional<ComponentKind> SceneTreeModel::kindAt(const QModelIndex& index) const {
    if (!index.isValid() || isCloth(index)) return std::nullopt;
    const int g = index.internalId() == kGroupId ? index.row() - kFirstGroupRow
                                                 : static_cast<int>(index.internalId() - 1);
    if (g < 0 || g >= static_cast<int>(kGroupKinds.size())) return std::nullopt;
    return kGroupKinds[static_cast<std::size_t>(g)];
}

}  // namespace weft::editor
