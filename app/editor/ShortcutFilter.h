#pragma once
// The window's keyboard shortcuts wherever the focus is in it, except while a text field is
// being edited.
//
// Installed on the application, it watches the key events of one window's widgets:
//  - a widget that is not a text field (the scene tree, a check box, a slider, a button)
//    never keeps a key that one of the window's actions has as its shortcut: Space plays,
//    whatever was clicked last;
//  - a text field (a line edit, a spin box, an editable combo box, a text edit) keeps its keys
//    while it has the focus, but a spin box, which takes numbers only, lets go of the letters
//    (but the e of an exponent) and of Space;
//  - Escape in a text field leaves it, and so does Enter once the field has taken its value:
//    the focus goes back to the home widget (the viewport), where every key works.

#include <QObject>
#include <QPointer>

class QKeyEvent;
class QWidget;

namespace weft::editor {

// Whether the widget takes typed text: the keys typed there belong to it.
bool isTextField(const QWidget* widget);

class ShortcutFilter : public QObject {
    Q_OBJECT
public:
    // Watches `window`'s widgets; `home` takes the focus when a text field is left.
    ShortcutFilter(QWidget* window, QWidget* home);
    ~ShortcutFilter() override;

    // Whether one of the window's enabled actions has this key as its shortcut.
    bool isWindowShortcut(const QKeyEvent& event) const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QPointer<QWidget> window_;
    QPointer<QWidget> home_;
};

}  // namespace weft::editor
