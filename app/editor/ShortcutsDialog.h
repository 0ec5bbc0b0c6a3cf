#pragma once
// Help > Keyboard Shortcuts: every shortcut of the window's menus (read from their actions,
// so the list is never out of date) and the viewport's keys and mouse gestures.

#include <QDialog>

class QMainWindow;
class QTableWidget;

namespace weft::editor {

class ShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    explicit ShortcutsDialog(QMainWindow& window);
    QTableWidget* table() const { return table_; }

    struct Entry {
        QString keys;
        QString what;
        QString where;  // the menu, or "Viewport"
    };
    // The menus' shortcuts in menu order, then the viewport's own.
    static QList<Entry> entries(const QMainWindow& window);

private:
    QTableWidget* table_ = nullptr;
};

}  // namespace weft::editor
