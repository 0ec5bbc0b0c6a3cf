// The scene tree and the plugins window: components listed by kind, added from the
// registry's list of the selected kind, removed, moved, enabled and disabled through the
// panel, each edit undone and redone; plugin files listed with their status, and one more
// loaded at run time.

#include "EditorDocument.h"
#include "ParameterPanel.h"
#include "PluginsDialog.h"
#include "SceneTreeModel.h"
#include "SceneTreePanel.h"
#include "TestComponents.h"

#include <weft/SceneIO.h>

#include <QAction>
#include <QItemSelectionModel>
#include <QMenu>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeView>
#include <QtTest>

#include <memory>

using namespace weft;
using namespace weft::editor;

Q_DECLARE_METATYPE(weft::Component*)

namespace {

template <class T>
std::shared_ptr<T> make(const Registry& registry, const std::string& type,
                        const std::string& name = {}) {
    auto component = std::dynamic_pointer_cast<T>(registry.create(type));
    if (component && !name.empty()) component->setName(name);
    return component;
}

// A 3 x 3 grid with the test integrator, two forces (test_force and second_force, also a
// test_force), a collider and a constraint. The document takes its scenes from files, so
// the scene built here is saved and opened.
bool openTestScene(EditorDocument& doc, const Registry& registry, const QString& path,
                   QString* error) {
    Scene scene;
    scene.name = "tree test";
    GridSpec grid;
    grid.rows = 3;
    grid.cols = 3;
    scene.cloth.grid = grid;
    scene.integrator = make<Integrator>(registry, "test_integrator");
    scene.forces.push_back(make<Force>(registry, "test_force"));
    scene.forces.push_back(make<Force>(registry, "test_force", "second_force"));
    scene.colliders.push_back(make<Collider>(registry, "test_collider"));
    scene.constraints.push_back(make<Constraint>(registry, "test_constraint"));
    saveScene(scene, path.toStdString());
    return doc.open(path, error);
}

// The names under a group row, in the tree's order.
QStringList childNames(const SceneTreeModel& model, ComponentKind kind) {
    const QModelIndex group = model.groupIndex(kind);
    QStringList names;
    for (int r = 0; r < model.rowCount(group); ++r)
        names << model.data(model.index(r, SceneTreeModel::NameColumn, group)).toString();
    return names;
}

// A type's action anywhere in the Add menu (a submenu per kind).
QAction* menuAction(QMenu* menu, const QString& type) {
    for (QAction* action : menu->actions()) {
        if (QMenu* sub = action->menu()) {
            if (QAction* found = menuAction(sub, type)) return found;
        } else if (action->data().toString() == type) {
            return action;
        }
    }
    return nullptr;
}

// The types of the Add menu's first submenu: the selected row's kind.
QStringList menuTypes(QMenu* menu) {
    QStringList types;
    if (!menu->actions().isEmpty() && menu->actions().front()->menu())
        menu = menu->actions().front()->menu();
    for (QAction* action : menu->actions())
        if (!action->data().toString().isEmpty()) types << action->data().toString();
    return types;
}

}  // namespace

class TestSceneTree : public QObject {
    Q_OBJECT

    Registry registry_;
    std::unique_ptr<QTemporaryDir> dir_;
    std::unique_ptr<EditorDocument> doc_;
    std::unique_ptr<SceneTreePanel> tree_;

    Component* find(const std::string& name) {
        return doc_->controller().locked([&] { return doc_->scene().find(name); });
    }
    std::vector<Component*> forces() {
        return doc_->controller().locked([&] {
            std::vector<Component*> list;
            for (const auto& f : doc_->scene().forces) list.push_back(f.get());
            return list;
        });
    }
    void select(const QModelIndex& index) {
        tree_->view()->selectionModel()->setCurrentIndex(index,
                                                         QItemSelectionModel::ClearAndSelect |
                                                             QItemSelectionModel::Rows);
    }

private Q_SLOTS:
    void initTestCase() {
        qRegisterMetaType<weft::Component*>();
        test::addTestComponents(registry_);
        test::addStandardStandIns(registry_);
    }

    void init() {
        dir_ = std::make_unique<QTemporaryDir>();
        doc_ = std::make_unique<EditorDocument>(registry_);
        QString error;
        QVERIFY2(openTestScene(*doc_, registry_, dir_->filePath("scene.yaml"), &error),
                 qPrintable(error));
        tree_ = std::make_unique<SceneTreePanel>(*doc_);
        tree_->resize(400, 600);
        tree_->show();
        QVERIFY(QTest::qWaitForWindowExposed(tree_.get()));
    }

    void cleanup() {
        tree_.reset();
        doc_.reset();
        dir_.reset();
    }

    void listsTheComponentsByKind() {
        const SceneTreeModel& model = *tree_->model();
        // The cloth's row first, with its source in the second column, then the four kinds.
        QCOMPARE(model.rowCount(), 5);
        QCOMPARE(model.data(model.index(0, 0)).toString(), QString("Cloth"));
        QCOMPARE(model.data(model.index(0, 1)).toString(), QString("grid 3 × 3"));
        QCOMPARE(model.rowCount(model.index(0, 0)), 0);
        QVERIFY(model.isCloth(model.index(0, 0)));
        QVERIFY(!model.kindAt(model.index(0, 0)));
        QCOMPARE(model.data(model.index(1, 0)).toString(), QString("Integrator"));
        QCOMPARE(model.data(model.index(2, 0)).toString(), QString("Forces"));
        QCOMPARE(model.data(model.index(3, 0)).toString(), QString("Colliders"));
        QCOMPARE(model.data(model.index(4, 0)).toString(), QString("Constraints"));

        QCOMPARE(childNames(model, ComponentKind::Integrator), QStringList{"test_integrator"});
        QCOMPARE(childNames(model, ComponentKind::Force),
                 (QStringList{"test_force", "second_force"}));
        QCOMPARE(childNames(model, ComponentKind::Collider), QStringList{"test_collider"});
        QCOMPARE(childNames(model, ComponentKind::Constraint), QStringList{"test_constraint"});

        // The type in the second column; identity both ways.
        const QModelIndex second = model.indexOf(find("second_force"));
        QCOMPARE(second.row(), 1);
        QCOMPARE(model.data(second.siblingAtColumn(SceneTreeModel::TypeColumn)).toString(),
                 QString("test_force"));
        QCOMPARE(model.componentAt(second), find("second_force"));
        QVERIFY(!model.componentAt(model.groupIndex(ComponentKind::Force)));
        QCOMPARE(model.kindAt(second), std::optional<ComponentKind>(ComponentKind::Force));

        // Forces, colliders and constraints have an enabled check box; the integrator not.
        QCOMPARE(model.data(second, Qt::CheckStateRole).toInt(), int(Qt::Checked));
        QVERIFY(!model.data(model.indexOf(find("integrator")), Qt::CheckStateRole).isValid());
        QVERIFY(model.data(second, Qt::ToolTipRole)
                    .toString()
                    .contains("A force with a parameter of every type."));
    }

    void addsATypeFromTheRegistrysListOfTheSelectedKind() {
        QSignalSpy selected(tree_.get(), &SceneTreePanel::componentSelected);
        select(tree_->model()->groupIndex(ComponentKind::Force));
        QMenu* menu = tree_->addMenu();
        // The force types of TestComponents.h: test_force and the stand-ins gravity,
        // springs and wind, in name order.
        QCOMPARE(menuTypes(menu), (QStringList{"gravity", "springs", "test_force", "wind"}));
        QAction* wind = menuAction(menu, "wind");
        QCOMPARE(wind->toolTip(), QString("Stand-in wind."));

        wind->trigger();
        std::vector<Component*> list = forces();
        QCOMPARE(list.size(), std::size_t(3));
        Component* added = list[2];
        QCOMPARE(doc_->controller().locked([&] { return added->type(); }), std::string("wind"));
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Force),
                 (QStringList{"test_force", "second_force", "wind"}));
        // The new component is selected, and the parameter panel is told.
        QCOMPARE(tree_->selectedComponent(), added);
        QVERIFY(!selected.isEmpty());
        QCOMPARE(selected.last().at(0).value<Component*>(), added);

        doc_->undoStack().undo();
        QCOMPARE(forces().size(), std::size_t(2));
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Force),
                 (QStringList{"test_force", "second_force"}));
        QVERIFY(!tree_->selectedComponent());
        doc_->undoStack().redo();
        QCOMPARE(forces().size(), std::size_t(3));
        QCOMPARE(forces()[2], added);  // the same object comes back

        // Every kind in a submenu, whatever is selected (the selected kind first).
        select(tree_->model()->groupIndex(ComponentKind::Force));
        QCOMPARE(tree_->addMenu()->actions().size(), 4);
        QCOMPARE(tree_->addMenu()->actions().front()->text(),
                 SceneTreeModel::groupTitle(ComponentKind::Force));
        tree_->view()->clearSelection();
        QCOMPARE(tree_->addMenu()->actions().size(), 4);
    }

    void addingAnIntegratorReplacesIt() {
        Component* before = find("integrator");
        select(tree_->model()->groupIndex(ComponentKind::Integrator));
        QMenu* menu = tree_->addMenu();
        QCOMPARE(menuTypes(menu), (QStringList{"semi_implicit_euler", "test_integrator"}));
        menuAction(menu, "semi_implicit_euler")->trigger();
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Integrator),
                 QStringList{"semi_implicit_euler"});
        QCOMPARE(doc_->controller().locked([&] { return doc_->scene().integrator->type(); }),
                 std::string("semi_implicit_euler"));
        doc_->undoStack().undo();
        QCOMPARE(find("integrator"), before);
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Integrator),
                 QStringList{"test_integrator"});
    }

    void removesTheSelectedComponent() {
        Component* second = find("second_force");
        tree_->selectComponent(second);
        QCOMPARE(tree_->selectedComponent(), second);
        QVERIFY(tree_->removeAction()->isEnabled());
        QSignalSpy selected(tree_.get(), &SceneTreePanel::componentSelected);
        tree_->removeAction()->trigger();
        QCOMPARE(forces(), std::vector<Component*>{find("test_force")});
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Force), QStringList{"test_force"});
        QCOMPARE(selected.size(), 1);
        QVERIFY(!selected.last().at(0).value<Component*>());

        doc_->undoStack().undo();
        QCOMPARE(forces(), (std::vector<Component*>{find("test_force"), second}));
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Force),
                 (QStringList{"test_force", "second_force"}));
        doc_->undoStack().redo();
        QCOMPARE(forces().size(), std::size_t(1));

        // A scene needs its integrator: it can be replaced, not removed.
        tree_->selectComponent(find("integrator"));
        QVERIFY(!tree_->removeAction()->isEnabled());
        tree_->removeAction()->trigger();
        QVERIFY(find("integrator"));
    }

    void movesWithinItsList() {
        Component* first = find("test_force");
        Component* second = find("second_force");
        tree_->selectComponent(second);
        QVERIFY(tree_->moveUpAction()->isEnabled());
        QVERIFY(!tree_->moveDownAction()->isEnabled());  // already last

        tree_->moveUpAction()->trigger();
        QCOMPARE(forces(), (std::vector<Component*>{second, first}));
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Force),
                 (QStringList{"second_force", "test_force"}));
        // The moved component stays selected, now first.
        QCOMPARE(tree_->selectedComponent(), second);
        QVERIFY(!tree_->moveUpAction()->isEnabled());
        QVERIFY(tree_->moveDownAction()->isEnabled());

        doc_->undoStack().undo();
        QCOMPARE(forces(), (std::vector<Component*>{first, second}));
        QCOMPARE(childNames(*tree_->model(), ComponentKind::Force),
                 (QStringList{"test_force", "second_force"}));
        tree_->selectComponent(first);
        tree_->moveDownAction()->trigger();
        QCOMPARE(forces(), (std::vector<Component*>{second, first}));
    }

    void enablesAndDisablesThroughTheCheckBox() {
        SceneTreeModel& model = *tree_->model();
        Component* collider = find("test_collider");
        auto enabled = [&] {
            return doc_->controller().locked([&] { return collider->enabled(); });
        };
        QVERIFY(enabled());
        tree_->selectComponent(collider);

        QVERIFY(model.setData(model.indexOf(collider), Qt::Unchecked, Qt::CheckStateRole));
        QVERIFY(!enabled());
        QCOMPARE(model.data(model.indexOf(collider), Qt::CheckStateRole).toInt(),
                 int(Qt::Unchecked));
        // Toggling keeps the selection (no reset of the tree).
        QCOMPARE(tree_->selectedComponent(), collider);

        doc_->undoStack().undo();
        QVERIFY(enabled());
        QCOMPARE(model.data(model.indexOf(collider), Qt::CheckStateRole).toInt(), int(Qt::Checked));
        doc_->undoStack().redo();
        QVERIFY(!enabled());
        QCOMPARE(model.data(model.indexOf(collider), Qt::CheckStateRole).toInt(),
                 int(Qt::Unchecked));
        // The integrator has no enabled state to toggle.
        QVERIFY(!model.setData(model.indexOf(find("integrator")), Qt::Unchecked,
                               Qt::CheckStateRole));
    }

    void selectionDrivesTheParameterPanel() {
        ParameterPanel panel(*doc_);
        connect(tree_.get(), &SceneTreePanel::componentSelected, &panel,
                &ParameterPanel::setComponent);
        Component* collider = find("test_collider");
        tree_->selectComponent(collider);
        QCOMPARE(panel.component(), collider);
        select(tree_->model()->groupIndex(ComponentKind::Force));
        QVERIFY(!panel.component());
        // Removing the selected component empties the panel too.
        tree_->selectComponent(collider);
        tree_->removeAction()->trigger();
        QVERIFY(!panel.component());
    }

    void pluginsDialogListsFilesAndLoadsAnother() {
        Registry registry;
        test::addTestComponents(registry);
        EditorDocument doc(registry);
        QTemporaryDir dir;
        QString error;
        QVERIFY2(openTestScene(doc, registry, dir.filePath("scene.yaml"), &error),
                 qPrintable(error));
        SceneTreePanel tree(doc);
        PluginsDialog dialog(registry);
        QCOMPARE(dialog.filesTable()->rowCount(), 0);
        QCOMPARE(dialog.typesTable()->rowCount(), 4);  // the four test components

        const QString plugins = QStringLiteral(WEFT_TEST_PLUGIN_DIR);
        // A library without the entry point: listed with its status and the reason.
        QCOMPARE(dialog.loadPluginFile(plugins + "/weft_not_a_plugin.so"),
                 PluginStatus::NotAPlugin);
        QCOMPARE(dialog.filesTable()->rowCount(), 1);
        QCOMPARE(dialog.filesTable()->item(0, PluginsDialog::FileColumn)->text(),
                 QString("weft_not_a_plugin.so"));
        QCOMPARE(dialog.filesTable()->item(0, PluginsDialog::StatusColumn)->text(),
                 QString(pluginStatusName(PluginStatus::NotAPlugin)));
        QVERIFY(dialog.filesTable()
                    ->item(0, PluginsDialog::MessageColumn)
                    ->toolTip()
                    .contains("weft_plugin_entry"));
        QCOMPARE(dialog.typesTable()->rowCount(), 4);

        // fake_good registers fake_force and fake_floor (tests/fakeplugins/fake_good.cpp).
        QCOMPARE(dialog.loadPluginFile(plugins + "/weft_fake_good.so"), PluginStatus::Loaded);
        QCOMPARE(dialog.filesTable()->rowCount(), 2);
        QCOMPARE(dialog.filesTable()->currentRow(), 1);
        QCOMPARE(dialog.filesTable()->item(1, PluginsDialog::PluginColumn)->text(),
                 QString("fake_good"));
        QCOMPARE(dialog.filesTable()->item(1, PluginsDialog::VersionColumn)->text(),
                 QString("1.0.0"));
        QCOMPARE(dialog.filesTable()->item(1, PluginsDialog::TypesColumn)->text(),
                 QString("fake_force, fake_floor"));
        QCOMPARE(dialog.typesTable()->rowCount(), 6);
        bool listed = false;
        for (int r = 0; r < dialog.typesTable()->rowCount(); ++r) {
            if (dialog.typesTable()->item(r, PluginsDialog::TypeColumn)->text() != "fake_floor")
                continue;
            listed = true;
            QCOMPARE(dialog.typesTable()->item(r, PluginsDialog::KindColumn)->text(),
                     QString("collider"));
            QCOMPARE(dialog.typesTable()->item(r, PluginsDialog::DescriptionColumn)->text(),
                     QString("Keeps particles above a height."));
            QCOMPARE(dialog.typesTable()->item(r, PluginsDialog::OriginColumn)->text(),
                     QString("weft_fake_good.so"));
        }
        QVERIFY(listed);

        // The new type is offered at once, with no editor change, and gets a panel.
        tree.view()->selectionModel()->setCurrentIndex(
            tree.model()->groupIndex(ComponentKind::Force),
            QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        QAction* fake = menuAction(tree.addMenu(), "fake_force");
        QVERIFY(fake);
        QCOMPARE(fake->toolTip(), QString("Adds a constant force to every particle."));
        ParameterPanel panel(doc);
        connect(&tree, &SceneTreePanel::componentSelected, &panel, &ParameterPanel::setComponent);
        fake->trigger();
        QVERIFY(panel.component());
        QCOMPARE(doc.controller().locked([&] { return panel.component()->type(); }),
                 std::string("fake_force"));
        const std::size_t parameters =
            doc.controller().locked([&] { return panel.component()->params().all().size(); });
        QCOMPARE(std::size_t(panel.editors().size()), parameters);
    }
};

QTEST_MAIN(TestSceneTree)
#include "test_scene_tree.moc"
