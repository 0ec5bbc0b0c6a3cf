// The parameter panel built from reflection alone: one editor of the right kind per
// parameter of the test components, edits typed into the widgets reaching the component
// through the undo stack, values changed behind the panel showing after its refresh,
// refused values, and the action buttons.

#include "EditorDocument.h"
#include "ParameterEditors.h"
#include "ParameterPanel.h"
#include "TestComponents.h"

#include <weft/SceneIO.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QtTest>

#include <functional>
#include <memory>

using namespace weft;
using namespace weft::editor;

namespace {

template <class T>
std::shared_ptr<T> make(const Registry& registry, const std::string& type,
                        const std::string& name = {}) {
    auto component = std::dynamic_pointer_cast<T>(registry.create(type));
    if (component && !name.empty()) component->setName(name);
    return component;
}

// A 3 x 3 grid (9 vertices) with one test component of each kind. The document takes its
// scenes from files, so the scene built here is saved and opened.
bool openTestScene(EditorDocument& doc, const Registry& registry, const QString& path,
                   QString* error) {
    Scene scene;
    scene.name = "panel test";
    GridSpec grid;
    grid.rows = 3;
    grid.cols = 3;
    grid.width = 1;
    grid.height = 1;
    scene.cloth.grid = grid;
    scene.integrator = make<Integrator>(registry, "test_integrator");
    scene.forces.push_back(make<Force>(registry, "test_force"));
    scene.colliders.push_back(make<Collider>(registry, "test_collider"));
    scene.constraints.push_back(make<Constraint>(registry, "test_constraint"));
    saveScene(scene, path.toStdString());
    return doc.open(path, error);
}

// Runs `answer` on the next modal dialog once it is shown (exec() blocks the test).
void answerNextDialog(std::function<void(QDialog*)> answer) {
    auto* timer = new QTimer;
    timer->setInterval(10);
    QObject::connect(timer, &QTimer::timeout, [timer, answer] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        timer->stop();
        timer->deleteLater();
        answer(dialog);
    });
    timer->start();
}

// Types into a spin box as a user does: everything selected, the text, then Enter.
void typeInto(QAbstractSpinBox* spin, const QString& text) {
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Return);
}

void typeInto(QLineEdit* edit, const QString& text) {
    edit->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
}

}  // namespace

class TestParameterPanel : public QObject {
    Q_OBJECT

    Registry registry_;
    std::unique_ptr<QTemporaryDir> dir_;
    std::unique_ptr<EditorDocument> doc_;
    std::unique_ptr<ParameterPanel> panel_;

    Component* find(const std::string& name) {
        return doc_->controller().locked([&] { return doc_->scene().find(name); });
    }
    template <class F>
    auto read(F&& f) {
        return doc_->controller().locked(std::forward<F>(f));
    }
    double strength(Component* c) {
        return read([&] { return c->params().getReal("strength"); });
    }

private Q_SLOTS:
    void initTestCase() { test::addTestComponents(registry_); }

    void init() {
        dir_ = std::make_unique<QTemporaryDir>();
        doc_ = std::make_unique<EditorDocument>(registry_);
        QString error;
        QVERIFY2(openTestScene(*doc_, registry_, dir_->filePath("scene.yaml"), &error),
                 qPrintable(error));
        panel_ = std::make_unique<ParameterPanel>(*doc_);
        panel_->resize(500, 900);
        panel_->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
    }

    void cleanup() {
        panel_.reset();
        doc_.reset();
        dir_.reset();
    }

    void buildsOneEditorOfTheRightKindPerParameter() {
        Component* force = find("test_force");
        panel_->setComponent(force);
        QCOMPARE(panel_->component(), force);
        // TestComponents.h: flag, count, strength, direction, mode, label, data_file, indices.
        QCOMPARE(panel_->editors().size(), 8);

        auto* flag = qobject_cast<BoolEditor*>(panel_->editor("flag"));
        QVERIFY(flag && flag->checkBox());
        QCOMPARE(flag->checkBox()->isChecked(), false);

        auto* count = qobject_cast<IntEditor*>(panel_->editor("count"));
        QVERIFY(count);
        QCOMPARE(count->spinBox()->minimum(), 0);
        QCOMPARE(count->spinBox()->maximum(), 10);
        QCOMPARE(count->spinBox()->value(), 3);

        auto* strength = qobject_cast<RealEditor*>(panel_->editor("strength"));
        QVERIFY(strength);
        QCOMPARE(strength->spinBox()->minimum(), 0.0);
        QCOMPARE(strength->spinBox()->maximum(), 100.0);
        QCOMPARE(strength->spinBox()->value(), 1.5);
        QVERIFY2(strength->slider(), "a real with both ends of its range gets a slider");
        // 1.5 on [0, 100] is 1.5 % of the way: position 15 of 1000.
        QCOMPARE(strength->slider()->value(), 15);
        QCOMPARE(strength->spinBox()->text(), QString("1.5"));

        auto* direction = qobject_cast<Vec3Editor*>(panel_->editor("direction"));
        QVERIFY(direction);
        QCOMPARE(direction->spinBox(0)->value(), 0.0);
        QCOMPARE(direction->spinBox(2)->value(), 1.0);

        auto* mode = qobject_cast<EnumEditor*>(panel_->editor("mode"));
        QVERIFY(mode);
        QCOMPARE(mode->comboBox()->count(), 3);
        QCOMPARE(mode->comboBox()->itemText(0), QString("calm"));
        QCOMPARE(mode->comboBox()->itemText(2), QString("wild"));
        QCOMPARE(mode->comboBox()->currentText(), QString("calm"));

        auto* label = qobject_cast<StringEditor*>(panel_->editor("label"));
        QVERIFY(label);
        QCOMPARE(label->lineEdit()->text(), QString("none"));

        auto* file = qobject_cast<FileEditor*>(panel_->editor("data_file"));
        QVERIFY(file && file->browseButton());
        QCOMPARE(file->spec().fileFilter, std::string("Data (*.txt)"));
        // A file chosen in the scene's folder is stored relative to it.
        file->setBaseDirectory(dir_->path());
        QCOMPARE(file->storedPath(dir_->filePath("sub/data.txt")), QString("sub/data.txt"));

        auto* indices = qobject_cast<IntListEditor*>(panel_->editor("indices"));
        QVERIFY(indices);
        QCOMPARE(indices->lineEdit()->text(), QString());

        // Help, unit and range as tooltip; the unit in the label.
        const QString tip = strength->toolTip();
        QVERIFY2(tip.contains("A magnitude.") && tip.contains("N") && tip.contains("[0, 100]"),
                 qPrintable(tip));
        QCOMPARE(parameterLabel(strength->spec()), QString("strength (N)"));
        bool labelled = false;
        for (QLabel* l : panel_->findChildren<QLabel*>())
            labelled = labelled || l->text() == "strength (N)";
        QVERIFY(labelled);

        QVERIFY(panel_->actionButton("kick"));
        QCOMPARE(panel_->actionButton("kick")->toolTip(), QString("Adds the amount to strength."));
    }

    void groupsParametersAndUsesALogSliderForWideRanges() {
        panel_->setComponent(find("integrator"));
        // The eight of every test component plus the Integrator's dt and substeps.
        QCOMPARE(panel_->editors().size(), 10);
        QGroupBox* time = nullptr;
        for (QGroupBox* box : panel_->findChildren<QGroupBox*>())
            if (box->title() == "Time") time = box;
        QVERIFY2(time, "dt and substeps are declared in group Time");
        QVERIFY(time->isAncestorOf(panel_->editor("dt")));
        QVERIFY(time->isAncestorOf(panel_->editor("substeps")));
        QVERIFY(!time->isAncestorOf(panel_->editor("strength")));

        auto* dt = qobject_cast<RealEditor*>(panel_->editor("dt"));
        QVERIFY(dt && dt->slider());
        // [1e-7, 0.1] spans six decades: logarithmic, so 1e-3 sits at log(1e4)/log(1e6) = 2/3.
        QCOMPARE(dt->slider()->value(), 667);
        QCOMPARE(dt->spinBox()->text(), QString("0.001"));
        QCOMPARE(dt->spinBox()->minimum(), 1e-7);  // not rounded away by too few decimals
    }

    void editingTheWidgetsChangesTheComponent() {
        Component* force = find("test_force");
        panel_->setComponent(force);

        typeInto(qobject_cast<RealEditor*>(panel_->editor("strength"))->spinBox(), "42.5");
        QCOMPARE(strength(force), 42.5);

        typeInto(qobject_cast<IntEditor*>(panel_->editor("count"))->spinBox(), "7");
        QCOMPARE(read([&] { return force->params().getInt("count"); }), std::int64_t(7));

        qobject_cast<BoolEditor*>(panel_->editor("flag"))->checkBox()->click();
        QCOMPARE(read([&] { return force->params().getBool("flag"); }), true);

        qobject_cast<EnumEditor*>(panel_->editor("mode"))->comboBox()->setCurrentIndex(2);
        QCOMPARE(read([&] { return force->params().getString("mode"); }), std::string("wild"));

        typeInto(qobject_cast<Vec3Editor*>(panel_->editor("direction"))->spinBox(1), "-2");
        QCOMPARE(read([&] { return force->params().getVec3("direction"); }), Vec3d(0, -2, 1));

        typeInto(qobject_cast<StringEditor*>(panel_->editor("label"))->lineEdit(), "hello");
        QCOMPARE(read([&] { return force->params().getString("label"); }), std::string("hello"));

        typeInto(qobject_cast<FileEditor*>(panel_->editor("data_file"))->lineEdit(), "data.txt");
        QCOMPARE(read([&] { return force->params().getString("data_file"); }),
                 std::string("data.txt"));

        typeInto(qobject_cast<IntListEditor*>(panel_->editor("indices"))->lineEdit(), "0, 8");
        QCOMPARE(read([&] { return force->params().getIntList("indices"); }), (IntList{0, 8}));

        // Eight parameters edited, eight commands.
        QCOMPARE(doc_->undoStack().count(), 8);

        // The slider drives the spin box: position 500 of [0, 100] is 50.
        auto* real = qobject_cast<RealEditor*>(panel_->editor("strength"));
        real->slider()->setValue(500);
        QCOMPARE(real->spinBox()->value(), 50.0);
        QCOMPARE(strength(force), 50.0);

        // The log slider of dt: position 500 of [1e-7, 0.1] is 1e-7 * (1e6)^0.5 = 1e-4.
        Component* integrator = find("integrator");
        panel_->setComponent(integrator);
        qobject_cast<RealEditor*>(panel_->editor("dt"))->slider()->setValue(500);
        const double dt = read([&] { return integrator->params().getReal("dt"); });
        QVERIFY2(std::abs(dt - 1e-4) < 1e-12, qPrintable(QString::number(dt, 'g', 17)));
    }

    // A parameter a scene track animates is marked, read-only, and shows the value the track
    // gives it as the simulation steps: 10 strength per second.
    void showsTrackedParametersAsAnimated() {
        doc_->controller().locked([&] {
            doc_->scene().tracks.push_back({"test_force", "strength", {{0.0, 0.0}, {1.0, 10.0}}});
        });
        panel_->setComponent(find("test_force"));
        ParameterEditor* animated = panel_->editor("strength");
        QVERIFY(animated->property("animated").toBool());
        QVERIFY(!animated->isEnabled());
        QVERIFY(!panel_->editor("count")->property("animated").toBool());
        QVERIFY(panel_->editor("count")->isEnabled());
        const double dt = read([&] { return doc_->scene().integrator->timeStep(); });
        for (int s = 0; s < 3; ++s) doc_->controller().stepOnce();
        auto* spin = qobject_cast<RealEditor*>(animated)->spinBox();
        QTRY_COMPARE_WITH_TIMEOUT(spin->value(), spin->valueFromText(spin->textFromValue(30 * dt)),
                                  5 * ParameterPanel::kPollIntervalMs);
    }

    void changesBehindThePanelShowAfterTheRefresh() {
        Component* force = find("test_force");
        panel_->setComponent(force);
        auto* spin = qobject_cast<RealEditor*>(panel_->editor("strength"))->spinBox();

        // Through the document from code: parameterChanged refreshes at once.
        QVERIFY(doc_->setParameter(*force, "strength", 7.0));
        QCOMPARE(spin->value(), 7.0);

        // Directly in the component, as the simulation or an action might: no signal, only
        // the revision counter, which the panel polls.
        doc_->controller().locked([&] {
            force->params().set("count", std::int64_t(9));
            force->params().set("mode", std::string("gusty"));
        });
        auto* count = qobject_cast<IntEditor*>(panel_->editor("count"))->spinBox();
        auto* mode = qobject_cast<EnumEditor*>(panel_->editor("mode"))->comboBox();
        QTRY_COMPARE_WITH_TIMEOUT(count->value(), 9, 5 * ParameterPanel::kPollIntervalMs);
        QCOMPARE(mode->currentText(), QString("gusty"));
        // Showing a value is not an edit: nothing more on the undo stack.
        QCOMPARE(doc_->undoStack().count(), 1);
    }

    void undoAndRedoRestoreTheComponentAndTheWidget() {
        Component* force = find("test_force");
        panel_->setComponent(force);
        auto* spin = qobject_cast<RealEditor*>(panel_->editor("strength"))->spinBox();
        auto* combo = qobject_cast<EnumEditor*>(panel_->editor("mode"))->comboBox();
        auto* list = qobject_cast<IntListEditor*>(panel_->editor("indices"))->lineEdit();

        typeInto(spin, "20");
        combo->setCurrentIndex(1);
        typeInto(list, "3, 4");
        QCOMPARE(doc_->undoStack().count(), 3);

        doc_->undoStack().undo();
        QCOMPARE(read([&] { return force->params().getIntList("indices"); }), IntList{});
        QCOMPARE(list->text(), QString());
        doc_->undoStack().undo();
        QCOMPARE(read([&] { return force->params().getString("mode"); }), std::string("calm"));
        QCOMPARE(combo->currentText(), QString("calm"));
        doc_->undoStack().undo();
        QCOMPARE(strength(force), 1.5);
        QCOMPARE(spin->value(), 1.5);

        doc_->undoStack().redo();
        QCOMPARE(strength(force), 20.0);
        QCOMPARE(spin->value(), 20.0);
        doc_->undoStack().redo();
        QCOMPARE(combo->currentText(), QString("gusty"));
        doc_->undoStack().redo();
        QCOMPARE(read([&] { return force->params().getIntList("indices"); }), (IntList{3, 4}));
        QCOMPARE(list->text(), QString("3, 4"));
    }

    void refusesValuesOutOfRange() {
        Component* integrator = find("integrator");
        panel_->setComponent(integrator);
        auto* dt = qobject_cast<RealEditor*>(panel_->editor("dt"))->spinBox();

        // 5 s is above dt's maximum of 0.1 s: the spin box does not take it.
        typeInto(dt, "5");
        QCOMPARE(read([&] { return integrator->params().getReal("dt"); }), 1e-3);
        // 0 is below its minimum of 1e-7: refused on Enter, the old value comes back.
        typeInto(dt, "0");
        QCOMPARE(read([&] { return integrator->params().getReal("dt"); }), 1e-3);
        QCOMPARE(dt->value(), 1e-3);
        QCOMPARE(doc_->undoStack().count(), 0);

        // A list element below the minimum of 0, and text that is no list: marked, not applied.
        auto* indices = qobject_cast<IntListEditor*>(panel_->editor("indices"));
        typeInto(indices->lineEdit(), "-1, 2");
        QVERIFY(indices->hasInvalidText());
        QVERIFY2(indices->lineEdit()->toolTip().contains("at least 0"),
                 qPrintable(indices->lineEdit()->toolTip()));
        typeInto(indices->lineEdit(), "1, two");
        QVERIFY(indices->hasInvalidText());
        QCOMPARE(read([&] { return integrator->params().getIntList("indices"); }), IntList{});
        QCOMPARE(doc_->undoStack().count(), 0);
        typeInto(indices->lineEdit(), "1, 2");
        QVERIFY(!indices->hasInvalidText());
        QCOMPARE(read([&] { return integrator->params().getIntList("indices"); }), (IntList{1, 2}));

        // An editor that emits a value beyond the range (the panel does not trust widgets):
        // refused with the parameter and its range named, the widget reset.
        auto* strength = qobject_cast<RealEditor*>(panel_->editor("strength"));
        Q_EMIT strength->valueEdited(ParamValue(150.0));
        QCOMPARE(read([&] { return integrator->params().getReal("strength"); }), 1.5);
        QVERIFY2(panel_->lastError().contains("strength") &&
                     panel_->lastError().contains("[0, 100]"),
                 qPrintable(panel_->lastError()));
        QCOMPARE(strength->spinBox()->value(), 1.5);

        // A value the cloth refuses: test_constraint pins its indices, and the grid has 9
        // vertices (0..8), so vertex 20 fails attach(); the old list stays.
        Component* constraint = find("test_constraint");
        panel_->setComponent(constraint);
        auto* pinned = qobject_cast<IntListEditor*>(panel_->editor("indices"));
        typeInto(pinned->lineEdit(), "20");
        QCOMPARE(read([&] { return constraint->params().getIntList("indices"); }), IntList{});
        QVERIFY2(panel_->lastError().contains("20"), qPrintable(panel_->lastError()));
        QCOMPARE(pinned->lineEdit()->text(), QString());
        typeInto(pinned->lineEdit(), "8");
        QCOMPARE(read([&] { return constraint->params().getIntList("indices"); }), IntList{8});
        QVERIFY(panel_->lastError().isEmpty());
    }

    void actionButtonsInvokeTheAction() {
        Component* collider = find("test_collider");
        panel_->setComponent(collider);
        QPushButton* kick = panel_->actionButton("kick");
        QVERIFY(kick);

        // kick has an argument: a dialog asks for it with the same editors.
        answerNextDialog([](QDialog* dialog) {
            auto* amount = dialog->findChild<RealEditor*>("amount");
            QVERIFY(amount);
            QCOMPARE(amount->spinBox()->maximum(), 10.0);
            QCOMPARE(amount->spinBox()->value(), 1.0);  // its default
            amount->spinBox()->setValue(2.5);
            dialog->accept();
        });
        kick->click();
        // strength 1.5 + amount 2.5.
        QCOMPARE(strength(collider), 4.0);
        QCOMPARE(qobject_cast<RealEditor*>(panel_->editor("strength"))->spinBox()->value(), 4.0);

        // Cancelled: nothing runs.
        answerNextDialog([](QDialog* dialog) { dialog->reject(); });
        kick->click();
        QCOMPARE(strength(collider), 4.0);
        // What the action changed of the parameters (the scene as saved) is one undo step.
        QCOMPARE(doc_->undoStack().count(), 1);
        doc_->undoStack().undo();
        QCOMPARE(strength(collider), 1.5);
    }

    void emptiesWhenItsComponentLeavesTheScene() {
        Component* collider = find("test_collider");
        panel_->setComponent(collider);
        QCOMPARE(panel_->editors().size(), 8);
        doc_->removeComponent(*collider);
        QVERIFY(!panel_->component());
        QCOMPARE(panel_->editors().size(), 0);
        QVERIFY(!panel_->actionButton("kick"));
        doc_->undoStack().undo();
        QCOMPARE(find("test_collider"), collider);

        panel_->setComponent(collider);
        QCOMPARE(panel_->editors().size(), 8);
        QString error;
        QVERIFY(doc_->open(dir_->filePath("scene.yaml"), &error));
        QVERIFY(!panel_->component());
        QCOMPARE(panel_->editors().size(), 0);
    }
};

QTEST_MAIN(TestParameterPanel)
#include "test_parameter_panel.moc"
