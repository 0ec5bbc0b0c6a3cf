// A random user ("monkey") driving the editor's window for a bounded time, from a seed: menu
// actions, the shortcuts, clicks and drags in the viewport (on the cloth too, with and without
// the modifiers that pin), parameter edits through the panels and through the document with
// random and extreme values, components of every kind added, removed, moved, enabled and
// disabled, cloth edits, runs of undo and redo, the timeline, bad scenes that must be refused,
// good scenes, and save/load round trips.
//
// It fails on a crash or a sanitizer report (the run dies), an exception, a bad scene that
// opens or changes the scene, a good scene refused, and on a scene that its undo history does
// not explain: every so often, and at the end, everything is undone back to the last load and
// the scene must be the one loaded (its text as the scene writer writes it), then redone and
// be the one before.
//
// WEFT_MONKEY_SEED replays a run (default: from the clock; printed at start), WEFT_MONKEY_SECONDS
// bounds it (default 120), WEFT_MONKEY_LOG names a file that takes every action as it starts,
// for a run that crashes. docs/reliability.md says more.

#include "BadInputCorpus.h"
#include "ClothPanel.h"
#include "EditorDocument.h"
#include "GLDriverResidency.h"
#include "MainWindow.h"
#include "ParameterEditors.h"
#include "ParameterPanel.h"
#include "Picking.h"
#include "SceneTreePanel.h"
#include "TestSupport.h"
#include "TimelineDock.h"
#include "Viewport.h"

#include <weft/SceneIO.h>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

using namespace weft;
using namespace weft::editor;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kInt64Min = std::numeric_limits<std::int64_t>::min();
// Undo everything and compare, every this many actions.
constexpr int kHistoryCheckInterval = 40;

quint64 seedFromEnvironment() {
    bool ok = false;
    const quint64 seed = qEnvironmentVariable("WEFT_MONKEY_SEED").toULongLong(&ok);
    return ok ? seed : quint64(QDateTime::currentMSecsSinceEpoch());
}

double secondsFromEnvironment() {
    bool ok = false;
    const double seconds = qEnvironmentVariable("WEFT_MONKEY_SECONDS").toDouble(&ok);
    return ok && seconds > 0 ? seconds : 120.0;
}

// Copies a folder with everything in it: the monkey saves over the scenes it opens, so it
// opens copies.
bool copyFolder(const QString& from, const QString& to) {
    if (!QDir().mkpath(to)) return false;
    QDirIterator it(from, QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot | QDir::Hidden,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString source = it.next();
        const QString target = to + "/" + QDir(from).relativeFilePath(source);
        const bool copied =
            it.fileInfo().isDir() ? QDir().mkpath(target) : QFile::copy(source, target);
        if (!copied) return false;
    }
    return true;
}

// "line N: <a> | <b>": where two scene texts first differ.
QString firstDifference(const std::string& a, const std::string& b) {
    const QStringList left = QString::fromStdString(a).split('\n');
    const QStringList right = QString::fromStdString(b).split('\n');
    for (qsizetype k = 0; k < std::max(left.size(), right.size()); ++k) {
        const QString l = k < left.size() ? left[k] : QStringLiteral("(end)");
        const QString r = k < right.size() ? right[k] : QStringLiteral("(end)");
        if (l != r) return QString("line %1: expected `%2`, found `%3`").arg(k + 1).arg(l, r);
    }
    return QStringLiteral("no difference");
}

QString describe(const ParamValue& value) {
    return QString::fromStdString(formatValue(value)).left(60);
}

// Closes each modal window as soon as it shows (a dialog is rejected, a message box takes its
// escape button), so that a menu action that asks something returns as a cancelled one.
class ModalCloser : public QObject {
public:
    ModalCloser() {
        connect(&timer_, &QTimer::timeout, this, [this] {
            QWidget* modal = QApplication::activeModalWidget();
            if (!modal) modal = QApplication::activePopupWidget();
            if (!modal) return;
            ++closed_;
            if (auto* dialog = qobject_cast<QDialog*>(modal))
                dialog->reject();
            else
                modal->close();
        });
        timer_.start(20);
    }
    int closed() const { return closed_; }

private:
    QTimer timer_;
    int closed_ = 0;
};

// The random user, one action per step().
class Monkey {
public:
    Monkey(MainWindow& window, quint64 seed, const QString& folder)
        : window_(window), doc_(window.document()), rng_(seed), seed_(seed), folder_(folder) {
        const QString logPath = qEnvironmentVariable("WEFT_MONKEY_LOG");
        if (!logPath.isEmpty()) {
            logFile_.setFileName(logPath);
            if (!logFile_.open(QIODevice::WriteOnly | QIODevice::Truncate))
                fail("cannot write the log " + logPath);
        }
        for (const QString& name : QDir(folder_ + "/scenes").entryList({"*.yaml"}, QDir::Files))
            goodScenes_ << folder_ + "/scenes/" + name;
        for (const test::BadInputCase& c : test::badInputCases())
            // A case with plugins of its own needs a registry of its own (editor.bad_inputs
            // has one); here its types are simply unknown.
            if (c.plugins.isEmpty() && c.pluginFiles.isEmpty()) badCases_.push_back(c);
        collectMenuActions(window_.menuBar()->actions());
        tree_ = window_.findChild<SceneTreePanel*>();
        panel_ = window_.findChild<ParameterPanel*>();
        if (!tree_ || !panel_) fail("the window has no scene tree or parameter panel");
        QObject::connect(&doc_, &EditorDocument::sceneReplaced, &window_, [this] { ++loads_; });
    }

    bool ok() const { return failure_.isEmpty(); }
    QString failure() const { return failure_; }
    int actions() const { return index_; }
    const QStringList& log() const { return log_; }

    // Opens a first scene, the start of the history.
    void start() {
        log("start: open default.yaml");
        if (!window_.openFile(folder_ + "/scenes/default.yaml", true))
            return fail("the default scene does not open");
        noteLoad();
    }

    void step() {
        ++index_;
        using Step = void (Monkey::*)();
        struct Choice {
            int weight;
            Step step;
        };
        static const Choice choices[] = {
            {8, &Monkey::menuAction},    {10, &Monkey::key},
            {12, &Monkey::mouse},        {3, &Monkey::wheel},
            {10, &Monkey::panelEdit},    {10, &Monkey::setParameter},
            {5, &Monkey::addComponent},  {3, &Monkey::removeComponent},
            {3, &Monkey::moveComponent}, {3, &Monkey::toggleEnabled},
            {5, &Monkey::setCloth},      {8, &Monkey::undoRedo},
            {4, &Monkey::scrub},         {4, &Monkey::openBad},
            {2, &Monkey::openGood},      {2, &Monkey::saveRoundTrip},
            {6, &Monkey::run},           {3, &Monkey::pinVertex},
            {3, &Monkey::invokeAction},  {1, &Monkey::bake},
        };
        int total = 0;
        for (const Choice& c : choices) total += c.weight;
        int roll = pick(total);
        QElapsedTimer clock;
        clock.start();
        for (const Choice& c : choices) {
            if (roll < c.weight) {
                try {
                    (this->*c.step)();
                } catch (const std::exception& e) {
                    fail(QString("exception: %1").arg(e.what()));
                }
                break;
            }
            roll -= c.weight;
        }
        QCoreApplication::processEvents();
        noteLoad();
        if (ok() && index_ % kHistoryCheckInterval == 0) checkHistory();
        // A slow action is worth knowing about when the run is short of actions.
        if (clock.elapsed() > 1000) log(QString("(%1 ms)").arg(clock.elapsed()));
    }

    // Undoes everything back to the last load: the scene must be the one loaded; redoes
    // everything undone: the scene must be the one before.
    void checkHistory() {
        if (!ok()) return;
        log("check history");
        doc_.controller().setPlaying(false);
        QUndoStack& stack = doc_.undoStack();
        const int index = stack.index();
        const std::string before = yaml();
        QSignalSpy refused(&doc_, &EditorDocument::clothRefused);
        stack.setIndex(0);
        if (!refused.isEmpty())
            return fail("an undo could not rebuild its cloth: " +
                        refused.first().first().toString());
        const std::string bottom = yaml();
        if (bottom != baseline_)
            return fail(QString("undoing all %1 edits does not give the scene loaded: %2")
                            .arg(index)
                            .arg(firstDifference(baseline_, bottom)));
        stack.setIndex(stack.count());
        stack.setIndex(index);
        if (!refused.isEmpty())
            return fail("a redo could not rebuild its cloth: " +
                        refused.first().first().toString());
        const std::string after = yaml();
        if (after != before)
            return fail(QString("redoing the %1 edits does not give the scene back: %2")
                            .arg(index)
                            .arg(firstDifference(before, after)));
    }

    void fail(const QString& message) {
        if (failure_.isEmpty())
            failure_ = QString("seed %1, action %2: %3").arg(seed_).arg(index_).arg(message);
    }

private:
    // Random numbers.
    int pick(int n) { return n <= 1 ? 0 : std::uniform_int_distribution<int>(0, n - 1)(rng_); }
    bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
    double uniform(double a, double b) {
        return std::uniform_real_distribution<double>(a, b)(rng_);
    }
    template <class T>
    const T& oneOf(const std::vector<T>& items) {
        return items[std::size_t(pick(int(items.size())))];
    }

    void log(const QString& line) {
        const QString entry = QString("#%1 %2").arg(index_).arg(line);
        log_ << entry;
        if (logFile_.isOpen()) {
            logFile_.write(entry.toUtf8() + '\n');
            logFile_.flush();
        }
    }

    void collectMenuActions(const QList<QAction*>& actions) {
        for (QAction* action : actions) {
            if (action->menu()) {
                collectMenuActions(action->menu()->actions());
                continue;
            }
            if (action->isSeparator()) continue;
            // Quit closes the window the monkey drives.
            if (action->shortcut() == QKeySequence(QKeySequence::Quit)) continue;
            menuActions_ << action;
        }
    }

    std::string yaml() {
        return doc_.controller().locked([&] { return sceneToYaml(doc_.scene()); });
    }

    std::vector<Component*> components() {
        return doc_.controller().locked([&] { return doc_.scene().components(); });
    }

    Component* randomComponent() {
        const std::vector<Component*> all = components();
        return all.empty() ? nullptr : oneOf(all);
    }

    QString nameOf(Component& c) {
        return doc_.controller().locked([&] { return QString::fromStdString(c.name()); });
    }

    std::size_t particles() { return doc_.controller().frame().positions.size(); }

    // A real a user or a careless scene could give: within the range, at and past its ends,
    // zero, negative, huge, tiny, not finite.
    double randomReal(const ParamSpec* spec = nullptr) {
        std::vector<double> values = {0.0,
                                      -0.0,
                                      1.0,
                                      -1.0,
                                      0.5,
                                      1e-300,
                                      1e300,
                                      -1e300,
                                      kNaN,
                                      kInf,
                                      -kInf,
                                      1e9,
                                      -1e9,
                                      uniform(-100, 100),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min()};
        if (spec && spec->min) {
            values.push_back(*spec->min);
            values.push_back(std::nextafter(*spec->min, -kInf));
        }
        if (spec && spec->max) {
            values.push_back(*spec->max);
            values.push_back(std::nextafter(*spec->max, kInf));
        }
        if (spec && spec->min && spec->max && std::isfinite(*spec->max - *spec->min))
            for (int k = 0; k < 4; ++k) values.push_back(uniform(*spec->min, *spec->max));
        return oneOf(values);
    }

    std::int64_t randomInt(const ParamSpec* spec = nullptr) {
        std::vector<std::int64_t> values = {0,
                                            1,
                                            -1,
                                            2,
                                            7,
                                            kInt64Max,
                                            kInt64Min,
                                            1 << 20,
                                            -1000,
                                            std::int64_t(std::numeric_limits<int>::max()) + 1,
                                            std::int64_t(particles()),
                                            std::int64_t(pick(int(particles()) + 1))};
        if (spec && spec->min && std::abs(*spec->min) < 1e15) {
            values.push_back(std::int64_t(*spec->min));
            values.push_back(std::int64_t(*spec->min) - 1);
        }
        if (spec && spec->max && std::abs(*spec->max) < 1e15) {
            values.push_back(std::int64_t(*spec->max));
            values.push_back(std::int64_t(*spec->max) + 1);
        }
        return oneOf(values);
    }

    std::string randomText() {
        const std::vector<std::string> values = {
            "",
            "x",
            "does_not_exist.obj",
            "meshes/pillow.obj",
            "../scenes/meshes/table.obj",
            "default.yaml",
            "/",
            std::string(300, 'a'),
            "with space and ünïcödé",
            "top_corners",
            "0, 1, 2",
        };
        return oneOf(values);
    }

    // A value for the parameter: mostly of its type (valid or not), sometimes of another.
    ParamValue randomValue(const ParamSpec& spec) {
        if (chance(0.1)) {
            switch (pick(5)) {
            case 0: return chance(0.5);
            case 1: return randomInt();
            case 2: return randomReal();
            case 3: return Vec3d(randomReal(), randomReal(), randomReal());
            default: return randomText();
            }
        }
        switch (spec.type) {
        case ParamType::Bool: return chance(0.5);
        case ParamType::Int: return randomInt(&spec);
        case ParamType::Real: return randomReal(&spec);
        case ParamType::Vec3:
            return chance(0.5) ? Vec3d(randomReal(), randomReal(), randomReal())
                               : Vec3d(uniform(-2, 2), uniform(-2, 2), uniform(-2, 2));
        case ParamType::Enum:
            if (!spec.choices.empty() && chance(0.8)) return oneOf(spec.choices);
            return randomText();
        case ParamType::String:
        case ParamType::File: return randomText();
        case ParamType::IntList: {
            IntList list;
            const int n = pick(6);
            for (int k = 0; k < n; ++k)
                list.push_back(chance(0.8) ? std::int64_t(pick(int(particles()) + 2)) - 1
                                           : randomInt(&spec));
            return list;
        }
        }
        return 0.0;
    }

    // Actions.

    void menuAction() {
        QList<QAction*> enabled;
        for (const QPointer<QAction>& action : std::as_const(menuActions_))
            if (action && action->isEnabled()) enabled << action;
        // Open Recent's entries change as files are opened and saved.
        for (QAction* action : window_.menuBar()->findChildren<QAction*>())
            if (action->toolTip().startsWith(folder_) && action->isEnabled()) enabled << action;
        if (enabled.isEmpty()) return;
        QAction* action = enabled[pick(int(enabled.size()))];
        log("menu " + action->text().remove('&'));
        action->trigger();
    }

    void key() {
        struct Key {
            int key;
            Qt::KeyboardModifiers modifiers;
        };
        static const std::vector<Key> keys = {
            {Qt::Key_Space, {}},
            {Qt::Key_Period, {}},
            {Qt::Key_R, {}},
            {Qt::Key_P, {}},
            {Qt::Key_M, {}},
            {Qt::Key_Left, {}},
            {Qt::Key_Right, {}},
            {Qt::Key_Up, {}},
            {Qt::Key_Down, {}},
            {Qt::Key_PageUp, {}},
            {Qt::Key_PageDown, {}},
            {Qt::Key_W, {}},
            {Qt::Key_S, {}},
            {Qt::Key_A, {}},
            {Qt::Key_H, {}},
            {Qt::Key_C, {}},
            {Qt::Key_O, {}},
            {Qt::Key_K, {}},
            {Qt::Key_F, {}},
            {Qt::Key_Home, {}},
            {Qt::Key_Escape, {}},
            {Qt::Key_Z, Qt::ControlModifier},
            {Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier},
            {Qt::Key_Y, Qt::ControlModifier},
            {Qt::Key_S, Qt::ControlModifier},
            {Qt::Key_N, Qt::ControlModifier},
            {Qt::Key_O, Qt::ControlModifier},
            {Qt::Key_F1, {}},
        };
        const Key& k = oneOf(keys);
        QWidget* target = QApplication::focusWidget();
        if (!target || chance(0.5)) target = &window_.viewport();
        log(QString("key %1 on %2")
                .arg(QKeySequence(QKeyCombination(k.modifiers, Qt::Key(k.key))).toString(),
                     target->metaObject()->className()));
        QTest::keyClick(target, Qt::Key(k.key), k.modifiers);
    }

    void sendMouse(QEvent::Type type, const QPointF& at, Qt::MouseButton button,
                   Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers) {
        Viewport& view = window_.viewport();
        QMouseEvent event(type, at, view.mapToGlobal(at), button, buttons, modifiers);
        QCoreApplication::sendEvent(&view, &event);
    }

    // A point of the viewport: mostly where a particle shows, else anywhere (outside too).
    QPointF randomPoint() {
        Viewport& view = window_.viewport();
        const ClothFrame frame = doc_.controller().frame();
        if (!frame.positions.empty() && chance(0.6)) {
            const Vec3& p = oneOf(frame.positions);
            const auto pixel = projectToPixel(view.camera().viewProjection(),
                                              Vec2(view.width(), view.height()), p);
            if (pixel) return QPointF(pixel->x(), pixel->y());
        }
        return QPointF(uniform(-10, view.width() + 10), uniform(-10, view.height() + 10));
    }

    void mouse() {
        static const std::vector<Qt::MouseButton> buttons = {Qt::LeftButton, Qt::LeftButton,
                                                             Qt::LeftButton, Qt::MiddleButton,
                                                             Qt::RightButton};
        static const std::vector<Qt::KeyboardModifiers> modifiers = {Qt::NoModifier, Qt::NoModifier,
                                                                     Qt::ControlModifier,
                                                                     Qt::ShiftModifier,
                                                                     Qt::AltModifier};
        const Qt::MouseButton button = oneOf(buttons);
        const Qt::KeyboardModifiers mods = oneOf(modifiers);
        QPointF at = randomPoint();
        const int moves = pick(6);
        log(QString("mouse button %1 mods %2 at %3,%4, %5 moves")
                .arg(int(button))
                .arg(int(mods))
                .arg(at.x(), 0, 'f', 0)
                .arg(at.y(), 0, 'f', 0)
                .arg(moves));
        sendMouse(QEvent::MouseButtonPress, at, button, button, mods);
        for (int k = 0; k < moves; ++k) {
            at += QPointF(uniform(-40, 40), uniform(-40, 40));
            sendMouse(QEvent::MouseMove, at, Qt::NoButton, button, mods);
            if (chance(0.3)) QTest::qWait(pick(15));
        }
        sendMouse(QEvent::MouseButtonRelease, at, button, Qt::NoButton, mods);
    }

    void wheel() {
        Viewport& view = window_.viewport();
        const QPointF at = randomPoint();
        const int delta = oneOf(std::vector<int>{120, -120, 1200, -1200, 15});
        log(QString("wheel %1").arg(delta));
        QWheelEvent event(at, view.mapToGlobal(at), QPoint(), QPoint(0, delta), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(&view, &event);
    }

    // An edit through a panel's own widgets: the selected component's or the cloth's.
    void panelEdit() {
        QList<ParameterEditor*> editors;
        QList<QPushButton*> buttons;
        if (chance(0.25)) {
            tree_->selectCloth();
            editors = window_.clothPanel().findChildren<ParameterEditor*>();
        } else {
            Component* c = randomComponent();
            if (!c) return;
            tree_->selectComponent(c);
            editors = panel_->editors();
            // In the order of their names, not of the panel's hash: the same seed, the same
            // choice.
            std::sort(editors.begin(), editors.end(), [](ParameterEditor* a, ParameterEditor* b) {
                return a->spec().name < b->spec().name;
            });
            buttons = panel_->findChildren<QPushButton*>();
        }
        if (!buttons.isEmpty() && chance(0.1)) {
            QPushButton* button = buttons[pick(int(buttons.size()))];
            if (!button->isVisible() || !button->isEnabled()) return;
            log("panel button " + button->text());
            button->click();
            return;
        }
        QList<ParameterEditor*> usable;
        for (ParameterEditor* e : std::as_const(editors))
            if (e->isEnabled()) usable << e;
        if (usable.isEmpty()) return;
        ParameterEditor* editor = usable[pick(int(usable.size()))];
        const ParamSpec& spec = editor->spec();
        const QString name = QString::fromStdString(spec.name);
        if (auto* real = qobject_cast<RealEditor*>(editor)) {
            if (real->slider() && chance(0.3)) {
                QSlider* slider = real->slider();
                const int value =
                    slider->minimum() + pick(slider->maximum() - slider->minimum() + 1);
                log(QString("panel %1 slider %2").arg(name).arg(value));
                slider->setValue(value);
            } else {
                const double value = randomReal(&spec);
                log(QString("panel %1 spin %2").arg(name).arg(value));
                real->spinBox()->setValue(value);
            }
        } else if (auto* integer = qobject_cast<IntEditor*>(editor)) {
            const int value = int(std::clamp<std::int64_t>(randomInt(&spec), -2000000, 2000000));
            log(QString("panel %1 spin %2").arg(name).arg(value));
            integer->spinBox()->setValue(value);
        } else if (auto* boolean = qobject_cast<BoolEditor*>(editor)) {
            log(QString("panel %1 click").arg(name));
            boolean->checkBox()->click();
        } else if (auto* choice = qobject_cast<EnumEditor*>(editor)) {
            const int index = pick(choice->comboBox()->count());
            log(QString("panel %1 choice %2").arg(name).arg(index));
            choice->comboBox()->setCurrentIndex(index);
        } else if (auto* vector = qobject_cast<Vec3Editor*>(editor)) {
            const int axis = pick(3);
            const double value = randomReal();
            log(QString("panel %1[%2] spin %3").arg(name).arg(axis).arg(value));
            vector->spinBox(axis)->setValue(value);
        } else if (auto* file = qobject_cast<FileEditor*>(editor); file && chance(0.3)) {
            log(QString("panel %1 browse").arg(name));
            file->browseButton()->click();
        } else if (QLineEdit* line = editor->findChild<QLineEdit*>()) {
            QString text = QString::fromStdString(randomText());
            if (qobject_cast<IntListEditor*>(editor) && chance(0.7))
                text = QString("%1, %2").arg(pick(int(particles()) + 2) - 1).arg(randomInt());
            log(QString("panel %1 text '%2'").arg(name, text.left(40)));
            line->setText(text);
            QTest::keyClick(line, Qt::Key_Return);
        }
    }

    void setParameter() {
        Component* c = randomComponent();
        if (!c) return;
        const std::vector<ParamSpec> specs = doc_.controller().locked([&] {
            std::vector<ParamSpec> all;
            for (const Parameter& p : c->params().all()) all.push_back(p.spec);
            return all;
        });
        if (specs.empty()) return;
        const ParamSpec& spec = oneOf(specs);
        const ParamValue value = randomValue(spec);
        log(QString("set %1.%2 = %3")
                .arg(nameOf(*c), QString::fromStdString(spec.name), describe(value)));
        QString error;
        doc_.setParameter(*c, spec.name, value, &error);
    }

    void addComponent() {
        const std::vector<const ComponentInfo*> types = doc_.registry().components();
        if (types.empty()) return;
        const QString type = QString::fromStdString(oneOf(types)->type);
        log("add " + type);
        if (chance(0.5)) {
            tree_->addComponent(type);  // a refusal shows a message box
        } else {
            QString error;
            doc_.addComponent(type.toStdString(), &error);
        }
    }

    void removeComponent() {
        Component* c = randomComponent();
        if (!c) return;
        log("remove " + nameOf(*c));
        if (chance(0.5)) {
            tree_->selectComponent(c);
            tree_->removeAction()->trigger();
        } else {
            doc_.removeComponent(*c);
        }
    }

    void moveComponent() {
        Component* c = randomComponent();
        if (!c) return;
        const int delta = oneOf(std::vector<int>{-1, 1, -1, 1, -5, 7, -1000, 1000});
        log(QString("move %1 by %2").arg(nameOf(*c)).arg(delta));
        if (std::abs(delta) == 1 && chance(0.5)) {
            tree_->selectComponent(c);
            (delta < 0 ? tree_->moveUpAction() : tree_->moveDownAction())->trigger();
        } else {
            doc_.moveComponent(*c, delta);
        }
    }

    void toggleEnabled() {
        Component* c = randomComponent();
        if (!c) return;
        const bool enabled = doc_.controller().locked([&] { return c->enabled(); });
        log(QString("%1 %2").arg(enabled ? "disable" : "enable", nameOf(*c)));
        doc_.setEnabled(*c, !enabled);
    }

    double randomSize() {
        return oneOf(std::vector<double>{0.5, 1.0, 2.0, uniform(0.1, 3), 0.0, -1.0, kNaN, kInf,
                                         1e-9, 1e6});
    }

    void setCloth() {
        ClothSpec cloth = doc_.cloth();
        QString what;
        switch (pick(5)) {
        case 0:
        case 1: {
            GridSpec grid = cloth.grid.value_or(GridSpec{});
            const std::vector<int> counts = {2, 3, 4, 5, 6, 8, 10, 12, 1, 0, -3, 100000};
            grid.rows = chance(0.8) ? 2 + pick(11) : oneOf(counts);
            grid.cols = chance(0.8) ? 2 + pick(11) : oneOf(counts);
            if (chance(0.3)) grid.width = randomSize();
            if (chance(0.3)) grid.height = randomSize();
            if (chance(0.2)) grid.origin = Vec3d(randomReal(), uniform(-1, 1), uniform(-1, 1));
            if (chance(0.2)) grid.plane = chance(0.5) ? GridSpec::Plane::XY : GridSpec::Plane::XZ;
            cloth.grid = grid;
            cloth.mesh.clear();
            what = QString("grid %1 x %2, %3 x %4")
                       .arg(grid.rows)
                       .arg(grid.cols)
                       .arg(grid.width)
                       .arg(grid.height);
            break;
        }
        case 2:
            cloth.mass.mode = MassSpec::Mode(pick(3));
            cloth.mass.value = chance(0.7) ? uniform(0.01, 2) : randomReal();
            cloth.mass.perVertex.clear();
            what = QString("mass mode %1 value %2").arg(int(cloth.mass.mode)).arg(cloth.mass.value);
            break;
        case 3: {
            SpringClassSpec* classes[] = {&cloth.structural, &cloth.shear, &cloth.bend};
            SpringClassSpec& springs = *classes[pick(3)];
            springs.enabled = chance(0.7);
            springs.stiffness = chance(0.7) ? uniform(1, 2000) : randomReal();
            springs.damping = chance(0.7) ? uniform(0, 2) : randomReal();
            what = QString("springs %1 %2 %3")
                       .arg(int(springs.enabled))
                       .arg(springs.stiffness)
                       .arg(springs.damping);
            break;
        }
        default:
            cloth.grid.reset();
            cloth.mesh = oneOf(std::vector<std::string>{"meshes/pillow.obj", "meshes/table.obj",
                                                        "meshes/parachute.obj", "missing.obj"});
            what = "mesh " + QString::fromStdString(cloth.mesh);
            break;
        }
        log("cloth " + what);
        QString error;
        QStringList notes;
        doc_.setCloth(cloth, &error, &notes);
    }

    void undoRedo() {
        const int runs = 1 + pick(8);
        const bool undo = chance(0.6);
        const bool keys = chance(0.3);
        log(QString("%1 x%2%3").arg(undo ? "undo" : "redo").arg(runs).arg(keys ? " (keys)" : ""));
        for (int k = 0; k < runs; ++k) {
            if (keys)
                QTest::keyClick(&window_.viewport(), Qt::Key_Z,
                                undo ? Qt::ControlModifier
                                     : Qt::ControlModifier | Qt::ShiftModifier);
            else if (undo)
                doc_.undoStack().undo();
            else
                doc_.undoStack().redo();
        }
    }

    void scrub() {
        QSlider* slider = window_.timeline().slider();
        switch (pick(3)) {
        case 0: {
            const int value = slider->minimum() + pick(slider->maximum() - slider->minimum() + 1);
            log(QString("timeline %1 of %2").arg(value).arg(slider->maximum()));
            slider->setValue(value);
            break;
        }
        case 1:
            log("timeline step back");
            doc_.controller().stepBack();
            break;
        default: {
            const int frame = pick(doc_.controller().cache().size() + 3) - 1;
            log(QString("timeline seek %1").arg(frame));
            doc_.controller().seek(frame);
            break;
        }
        }
    }

    void openBad() {
        if (badCases_.empty()) return;
        const test::BadInputCase& c = oneOf(badCases_);
        const QString path = folder_ + "/bad/" + c.name + ".yaml";
        const bool quiet = chance(0.7);
        log("open bad " + c.name + (quiet ? "" : " (with its message box)"));
        const std::string before = yaml();
        const QString file = doc_.filePath();
        const int count = doc_.undoStack().count(), index = doc_.undoStack().index();
        const int loads = loads_;
        if (window_.openFile(path, quiet)) {
            if (c.outcome == "refused") return fail(c.name + " opened, but must be refused");
            return;
        }
        if (loads_ != loads) return fail(c.name + " was refused but announced a new scene");
        if (yaml() != before)
            return fail(c.name +
                        " was refused but changed the scene: " + firstDifference(before, yaml()));
        if (doc_.filePath() != file || doc_.undoStack().count() != count ||
            doc_.undoStack().index() != index)
            return fail(c.name + " was refused but changed the file or the undo history");
    }

    void openGood() {
        const QString path = goodScenes_[pick(int(goodScenes_.size()))];
        bool opened = false;
        switch (pick(3)) {
        case 0:
            log("open " + QFileInfo(path).fileName());
            opened = window_.openFile(path, true);
            break;
        case 1:
            log("new from preset " + QFileInfo(path).fileName());
            opened = window_.newFromPreset(path, true);
            break;
        default:
            log("new scene");
            opened = window_.newScene(true);
            break;
        }
        if (!opened) return fail("a good scene was refused: " + path);
    }

    // Checks the history, saves into the folder, and either opens the file again (the same
    // scene) or keeps editing on the same history, whose bottom is then the scene loaded as
    // it is written from its new folder.
    void saveRoundTrip() {
        checkHistory();
        if (!ok()) return;
        const QString path = QString("%1/saved/round_%2.yaml").arg(folder_).arg(index_);
        const bool reopen = chance(0.5);
        log(QString("save as %1%2").arg(QFileInfo(path).fileName(), reopen ? ", reopen" : ""));
        const std::string before = yaml();
        // Saved into its own folder, the scene's relative paths stay as they are.
        const bool sameFolder =
            !doc_.filePath().isEmpty() &&
            QFileInfo(doc_.filePath()).absolutePath() == QFileInfo(path).absolutePath();
        if (!window_.saveFileAs(path, true)) return fail("cannot save " + path);
        const std::string saved = yaml();
        if (sameFolder && saved != before)
            return fail("saving changed the scene: " + firstDifference(before, saved));
        if (doc_.isModified()) return fail("the scene is modified right after saving it");
        if (reopen) {
            QString error;
            if (!doc_.open(path, &error))
                return fail("the saved scene does not open again: " + error);
            if (yaml() != saved)
                return fail("the saved scene opens as another: " + firstDifference(saved, yaml()));
            return;
        }
        // The history goes on from the new folder: its bottom, as written from there.
        QUndoStack& stack = doc_.undoStack();
        const int index = stack.index();
        QSignalSpy refused(&doc_, &EditorDocument::clothRefused);
        stack.setIndex(0);
        baseline_ = yaml();
        stack.setIndex(index);
        if (!refused.isEmpty())
            return fail("after a save elsewhere, an undo or redo could not rebuild its cloth: " +
                        refused.first().first().toString());
        if (yaml() != saved)
            return fail("after a save, undoing and redoing changed the scene: " +
                        firstDifference(saved, yaml()));
    }

    void run() {
        SimulationController& controller = doc_.controller();
        switch (pick(3)) {
        case 0:
            log("play");
            controller.setPlaying(true);
            break;
        case 1:
            log("pause");
            controller.setPlaying(false);
            break;
        default:
            log("step");
            controller.stepOnce();
            break;
        }
        QTest::qWait(pick(60));
    }

    void pinVertex() {
        const Index vertex = Index(pick(int(particles()) + 4)) - 2;
        const bool pinned = chance(0.6);
        log(QString("%1 vertex %2").arg(pinned ? "pin" : "unpin").arg(vertex));
        QString error;
        doc_.setVertexPinned(vertex, pinned, &error);
    }

    void invokeAction() {
        Component* c = randomComponent();
        if (!c) return;
        const std::vector<Action> actions = doc_.controller().locked([&] {
            std::vector<Action> copies;
            for (const Action& a : c->actions()) copies.push_back({a.name, a.help, a.args, {}});
            return copies;
        });
        if (actions.empty()) return;
        const Action& action = oneOf(actions);
        ActionArgs args;
        for (const ParamSpec& arg : action.args)
            if (chance(0.5)) args[arg.name] = randomValue(arg);
        log(QString("action %1.%2 with %3 argument(s)")
                .arg(nameOf(*c), QString::fromStdString(action.name))
                .arg(args.size()));
        QString error;
        doc_.invokeAction(*c, action.name, args, &error);
    }

    void bake() {
        const double end = doc_.controller().stats().time + uniform(0.05, 0.3);
        log(QString("bake to %1 s").arg(end));
        QPointer<BakeJob> job = window_.timeline().startBake(end, true);
        QElapsedTimer clock;
        clock.start();
        while (job && clock.elapsed() < 10000) QTest::qWait(10);
        if (job) {
            job->cancel();
            job->wait();
        }
    }

    // A new scene (opened, New, a preset, Open Recent, by a call, a menu or a key) starts a
    // new history, from the scene as loaded.
    void noteLoad() {
        if (loads_ == lastLoads_) return;
        lastLoads_ = loads_;
        if (doc_.undoStack().count() != 0) return fail("a new scene kept an undo history");
        baseline_ = yaml();
    }

    MainWindow& window_;
    EditorDocument& doc_;
    std::mt19937_64 rng_;
    quint64 seed_;
    QString folder_;
    QStringList goodScenes_;
    std::vector<test::BadInputCase> badCases_;
    QList<QPointer<QAction>> menuActions_;
    SceneTreePanel* tree_ = nullptr;
    ParameterPanel* panel_ = nullptr;
    std::string baseline_;  // the scene as last loaded
    int loads_ = 0, lastLoads_ = 0;
    int index_ = 0;
    QString failure_;
    QStringList log_;
    QFile logFile_;
};

}  // namespace

class TestMonkey : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        // Settings of its own, without the recent files of other tests (which name files of
        // the source tree that Save would write over).
        QCoreApplication::setApplicationName("weft-monkey-test");
        QSettings().clear();
        QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    }
    void cleanupTestCase() { test::keepGLDriverLoaded(); }

    void randomUser() {
        const quint64 seed = seedFromEnvironment();
        const double seconds = secondsFromEnvironment();
        std::printf("monkey: seed %llu, %.0f s (WEFT_MONKEY_SEED=%llu replays it)\n",
                    static_cast<unsigned long long>(seed), seconds,
                    static_cast<unsigned long long>(seed));
        std::fflush(stdout);

        QTemporaryDir folder;
        QVERIFY(folder.isValid());
        QVERIFY(copyFolder(WEFT_SOURCE_DIR "/scenes", folder.filePath("scenes")));
        QVERIFY(copyFolder(WEFT_TEST_DATA_DIR "/bad", folder.filePath("bad")));
        QVERIFY(QDir().mkpath(folder.filePath("saved")));

        ModalCloser closer;
        MainWindow window(test::plugins());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));

        Monkey monkey(window, seed, folder.path());
        monkey.start();
        QElapsedTimer clock;
        clock.start();
        while (monkey.ok() && clock.elapsed() < qint64(seconds * 1000)) monkey.step();
        if (monkey.ok()) monkey.checkHistory();
        if (!window.isVisible()) monkey.fail("the window closed");
        const double elapsed = clock.elapsed() / 1000.0;
        window.document().controller().setPlaying(false);

        if (!monkey.ok()) {
            const QStringList& log = monkey.log();
            std::printf("monkey: the last actions (of %lld):\n",
                        static_cast<long long>(log.size()));
            for (qsizetype k = std::max<qsizetype>(0, log.size() - 60); k < log.size(); ++k)
                std::printf("  %s\n", qPrintable(log[k]));
            QFAIL(qPrintable(monkey.failure()));
        }
        std::printf("monkey: %d actions in %.1f s (%.1f per second), %d modal windows closed, "
                    "seed %llu\n",
                    monkey.actions(), elapsed, monkey.actions() / elapsed, closer.closed(),
                    static_cast<unsigned long long>(seed));
    }
};

QTEST_MAIN(TestMonkey)
#include "test_render_monkey.moc"
