#pragma once
// The notes of the scene's loading in the window: what the cloth's builder worked around
// (triangles without area dropped, non-manifold edges), each placed in the scene file. A
// button in the status bar says how many there are and opens them in a dialog; it is hidden
// for a scene without notes.

#include <QStringList>
#include <QToolButton>

namespace weft::editor {

class LoaderNotes : public QToolButton {
    Q_OBJECT
public:
    explicit LoaderNotes(QWidget* parent = nullptr);

    void setNotes(const QStringList& notes);
    const QStringList& notes() const { return notes_; }
    // The dialog's text: every note on a line of its own.
    QString detailsText() const { return notes_.join('\n'); }
    void showDetails();

private:
    QStringList notes_;
};

}  // namespace weft::editor
