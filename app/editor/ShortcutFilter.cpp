#include "ShortcutFilter.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QTimer>

namespace weft::editor {

namespace {

bool isSpinBox(const QWidget* widget) {
    return qobject_cast<const QAbstractSpinBox*>(widget) ||
           (widget && qobject_cast<const QAbstractSpinBox*>(widget->parentWidget()) &&
            qobject_cast<const QLineEdit*>(widget));
}

// Keys a number never contains: a spin box lets them go to the shortcuts.
bool isNotNumeric(const QKeyEvent& event) {
    if (event.modifiers() & ~(Qt::ShiftModifier | Qt::KeypadModifier)) return false;
    const int key = event.key();
    if (key == Qt::Key_Space) return true;
    return key >= Qt::Key_A && key <= Qt::Key_Z && key != Qt::Key_E;
}

}  // namespace

bool isTextField(const QWidget* widget) {
    if (!widget) return false;
    if (const auto* edit = qobject_cast<const QLineEdit*>(widget)) return !edit->isReadOnly();
    if (qobject_cast<const QAbstractSpinBox*>(widget)) return true;
    if (const auto* combo = qobject_cast<const QComboBox*>(widget)) return combo->isEditable();
    if (const auto* text = qobject_cast<const QTextEdit*>(widget)) return !text->isReadOnly();
    if (const auto* text = qobject_cast<const QPlainTextEdit*>(widget)) return !text->isReadOnly();
    return false;
}

ShortcutFilter::ShortcutFilter(QWidget* window, QWidget* home)
    : QObject(window), window_(window), home_(home) {
    qApp->installEventFilter(this);
}

ShortcutFilter::~ShortcutFilter() {
    if (qApp) qApp->removeEventFilter(this);
}

bool ShortcutFilter::isWindowShortcut(const QKeyEvent& event) const {
    if (!window_) return false;
    const QKeySequence pressed(event.keyCombination());
    for (const QAction* action : window_->findChildren<QAction*>()) {
        if (!action->isEnabled()) continue;
        for (const QKeySequence& shortcut : action->shortcuts())
            if (shortcut == pressed) return true;
    }
    return false;
}

bool ShortcutFilter::eventFilter(QObject* watched, QEvent* event) {
    const QEvent::Type type = event->type();
    if (type != QEvent::ShortcutOverride && type != QEvent::KeyPress) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || !window_ || widget->window() != window_) return false;
    const auto& key = static_cast<const QKeyEvent&>(*event);
    const bool text = isTextField(widget);

    if (type == QEvent::ShortcutOverride) {
        // Filtered out unaccepted, the override leaves the key to the shortcut.
        if (text) return isSpinBox(widget) && isNotNumeric(key) && isWindowShortcut(key);
        return isWindowShortcut(key);
    }
    if (!text || !home_) return false;
    if (key.key() == Qt::Key_Escape) {
        home_->setFocus(Qt::ShortcutFocusReason);
        return true;
    }
    if (key.key() == Qt::Key_Return || key.key() == Qt::Key_Enter) {
        // After the field has taken its value from this key.
        QTimer::singleShot(0, home_, [home = home_] {
            if (home) home->setFocus(Qt::ShortcutFocusReason);
        });
    }
    return false;
}

}  // namespace weft::editor
