#include "SceneTreePanel.h"

#include "EditorDocument.h"
#include "SceneTreeModel.h"

#include <QAction>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QMenu>
#include <QMessageBox>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>
#include <algorithm>
#include <iterator>
#include <vector>

namespace weft::editor {

SceneTreePanel::SceneTreePanel(EditorDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
    model_ = new SceneTreeModel(document_, this);
    view_ = new QTreeView(this);
    view_->setModel(model_);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setUniformRowHeights(true);
    view_->setAllColumnsShowFocus(true);
    view_->header()->setSectionResizeMode(SceneTreeModel::NameColumn, QHeaderView::Stretch);
    view_->header()->setStretchLastSection(false);
    view_->header()->setSectionResizeMode(SceneTreeModel::TypeColumn,
                                          QHeaderView::ResizeToContents);
    view_->setContextMenuPolicy(Qt::CustomContextMenu);
    view_->expandAll();

    addMenu_ = new QMenu(tr("Add"), this);
    addMenu_->setToolTipsVisible(true);
    addButton_ = new QToolButton(this);
    addButton_->setText(tr("Add"));
    addButton_->setToolTip(tr("Add an integrator, a force, a collider or a constraint"));
    addButton_->setPopupMode(QToolButton::InstantPopup);
    addButton_->setMenu(addMenu_);

    remove_ = new QAction(tr("Remove"), this);
    remove_->setShortcut(QKeySequence::Delete);
    remove_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    moveUp_ = new QAction(tr("Up"), this);
    moveUp_->setToolTip(tr("Move the component earlier in its list"));
    moveDown_ = new QAction(tr("Down"), this);
    moveDown_->setToolTip(tr("Move the component later in its list"));
    addAction(remove_);  // the shortcut works while the tree has focus

    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    buttons->addWidget(addButton_);
    for (QAction* action : {remove_, moveUp_, moveDown_}) {
        auto* button = new QToolButton(this);
        button->setDefaultAction(action);
        buttons->addWidget(button);
    }
    buttons->addStretch(1);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(buttons);
    layout->addWidget(view_, 1);

    connect(remove_, &QAction::triggered, this, &SceneTreePanel::removeSelected);
    connect(moveUp_, &QAction::triggered, this, [this] { moveSelected(-1); });
    connect(moveDown_, &QAction::triggered, this, [this] { moveSelected(+1); });
    connect(addMenu_, &QMenu::aboutToShow, this, &SceneTreePanel::rebuildAddMenu);
    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &SceneTreePanel::onSelectionChanged);
    // A reset clears the view's selection; the component selected before is selected again.
    connect(model_, &QAbstractItemModel::modelAboutToBeReset, this, [this] { restoring_ = true; });
    connect(model_, &QAbstractItemModel::modelReset, this, &SceneTreePanel::restoreSelection);
    connect(model_, &QAbstractItemModel::dataChanged, this, &SceneTreePanel::updateActions);
    // The model has reset by now; a new scene may reuse the old components' addresses, so
    // nothing of the old selection survives it.
    connect(&document_, &EditorDocument::sceneReplaced, this, [this] {
        selected_ = nullptr;
        view_->clearSelection();
        updateActions();
        if (clothSelected_) {
            clothSelected_ = false;
            Q_EMIT clothSelected(false);
        }
        Q_EMIT componentSelected(nullptr);
    });
    connect(view_, &QTreeView::customContextMenuRequested, this, [this](const QPoint& at) {
        const QModelIndex index = view_->indexAt(at);
        if (index.isValid())
            view_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect |
                                                                QItemSelectionModel::Rows);
        rebuildAddMenu();
        QMenu menu(this);
        menu.addMenu(addMenu_);
        menu.addSeparator();
        menu.addActions({remove_, moveUp_, moveDown_});
        menu.exec(view_->viewport()->mapToGlobal(at));
    });

    rebuildAddMenu();
    updateActions();
}

Component* SceneTreePanel::selectedComponent() const {
    const QModelIndexList rows = view_->selectionModel()->selectedRows(SceneTreeModel::NameColumn);
    return rows.isEmpty() ? nullptr : model_->componentAt(rows.first());
}

void SceneTreePanel::selectComponent(Component* component) {
    const QModelIndex index = model_->indexOf(component);
    if (!index.isValid()) {
        view_->clearSelection();
        return;
    }
    view_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect |
                                                        QItemSelectionModel::Rows);
    view_->scrollTo(index);
}

void SceneTreePanel::onSelectionChanged() {
    if (restoring_) return;
    Component* component = selectedComponent();
    const bool changed = component != selected_;
    selected_ = component;
    const bool cloth = isClothSelected();
    const bool clothChanged = cloth != clothSelected_;
    clothSelected_ = cloth;
    updateActions();
    if (clothChanged) Q_EMIT clothSelected(cloth);
    if (changed) Q_EMIT componentSelected(component);
}

void SceneTreePanel::restoreSelection() {
    view_->expandAll();
    const QModelIndex index = clothSelected_ ? model_->clothIndex() : model_->indexOf(selected_);
    if (index.isValid()) {
        view_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect |
                                                            QItemSelectionModel::Rows);
        restoring_ = false;
        updateActions();
        return;
    }
    restoring_ = false;
    const bool hadSelection = selected_ != nullptr;
    selected_ = nullptr;
    view_->clearSelection();
    updateActions();
    if (hadSelection) Q_EMIT componentSelected(nullptr);
}

QMenu* SceneTreePanel::addMenu() {
    rebuildAddMenu();
    return addMenu_;
}

bool SceneTreePanel::isClothSelected() const {
    const QModelIndexList rows = view_->selectionModel()->selectedRows(SceneTreeModel::NameColumn);
    return !rows.isEmpty() && model_->isCloth(rows.first());
}

void SceneTreePanel::selectCloth() {
    view_->selectionModel()->setCurrentIndex(
        model_->clothIndex(), QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

std::optional<ComponentKind> SceneTreePanel::selectedKind() const {
    const QModelIndexList rows = view_->selectionModel()->selectedRows(SceneTreeModel::NameColumn);
    return rows.isEmpty() ? std::nullopt : model_->kindAt(rows.first());
}

void SceneTreePanel::updateActions() {
    Component* component = selectedComponent();
    const bool movable = component && selectedKind() != ComponentKind::Integrator;
    const QModelIndex index = model_->indexOf(component);
    const int row = index.isValid() ? index.row() : -1;
    const int count = index.isValid() ? model_->rowCount(index.parent()) : 0;
    remove_->setEnabled(movable);
    remove_->setToolTip(component && !movable
                            ? tr("A scene needs an integrator: replace it through Add")
                            : tr("Remove the selected component"));
    moveUp_->setEnabled(movable && row > 0);
    moveDown_->setEnabled(movable && row >= 0 && row + 1 < count);
    addButton_->setEnabled(document_.hasScene());
}

void SceneTreePanel::rebuildAddMenu() {
    // Deleted later rather than by clear(): the menu may be rebuilt while one of its actions
    // is being triggered.
    for (QAction* action : addMenu_->actions()) {
        addMenu_->removeAction(action);
        if (action->parent() == addMenu_) action->deleteLater();
    }
    for (QMenu* sub : addMenu_->findChildren<QMenu*>(QString(), Qt::FindDirectChildrenOnly))
        sub->deleteLater();
    const std::optional<ComponentKind> kind = selectedKind();

    auto addTypes = [this](QMenu* menu, ComponentKind kind) {
        if (kind == ComponentKind::Integrator) menu->addSection(tr("Replaces the integrator"));
        const std::vector<const ComponentInfo*> infos = document_.registry().components(kind);
        for (const ComponentInfo* info : infos) {
            const QString type = QString::fromStdString(info->type);
            QAction* action = menu->addAction(type);
            action->setData(type);
            action->setToolTip(QString::fromStdString(info->description));
            action->setStatusTip(QString::fromStdString(info->description));
            connect(action, &QAction::triggered, this, [this, type] { addComponent(type); });
        }
        if (infos.empty()) {
            QAction* none = menu->addAction(
                tr("No %1 type is loaded").arg(QString::fromLatin1(componentKindName(kind))));
            none->setEnabled(false);
        }
    };

    // Every kind, whatever row is selected: a collider is added without first selecting the
    // Colliders group. The selected row's kind comes first.
    addMenu_->setTitle(tr("Add"));
    std::vector<ComponentKind> kinds(std::begin(SceneTreeModel::kGroupKinds),
                                     std::end(SceneTreeModel::kGroupKinds));
    if (kind)
        std::stable_partition(kinds.begin(), kinds.end(),
                              [&](ComponentKind k) { return k == *kind; });
    for (ComponentKind k : kinds) {
        QMenu* sub = addMenu_->addMenu(SceneTreeModel::groupTitle(k));
        sub->setToolTipsVisible(true);
        addTypes(sub, k);
    }
}

Component* SceneTreePanel::addComponent(const QString& type) {
    if (!document_.hasScene()) return nullptr;
    QString error;
    Component* component = document_.addComponent(type.toStdString(), &error);
    if (!component) {
        QMessageBox::warning(this, tr("Cannot add %1").arg(type), error);
        return nullptr;
    }
    selectComponent(component);
    return component;
}

void SceneTreePanel::removeSelected() {
    Component* component = selectedComponent();
    if (!component || selectedKind() == ComponentKind::Integrator) return;
    document_.removeComponent(*component);
}

void SceneTreePanel::moveSelected(int delta) {
    Component* component = selectedComponent();
    if (!component || selectedKind() == ComponentKind::Integrator) return;
    document_.moveComponent(*component, delta);
}

}  // namespace weft::editor
