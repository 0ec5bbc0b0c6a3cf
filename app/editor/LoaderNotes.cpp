#include "LoaderNotes.h"

#include <QMessageBox>

namespace weft::editor {

LoaderNotes::LoaderNotes(QWidget* parent) : QToolButton(parent) {
    setObjectName(QStringLiteral("loaderNotes"));
    setAutoRaise(true);
    setToolButtonStyle(Qt::ToolButtonTextOnly);
    connect(this, &QToolButton::clicked, this, &LoaderNotes::showDetails);
    hide();
}

void LoaderNotes::setNotes(const QStringList& notes) {
    notes_ = notes;
    setText(tr("\u26A0 %n note(s) on the scene", nullptr, int(notes_.size())));
    setToolTip(notes_.isEmpty() ? QString() : notes_.front() + (notes_.size() > 1 ? "\n…" : ""));
    setVisible(!notes_.isEmpty());
}

void LoaderNotes::showDetails() {
    if (notes_.isEmpty()) return;
    QMessageBox box(QMessageBox::Information, tr("Notes on the scene"),
                    tr("The scene loaded; its cloth was built with %n note(s):", nullptr,
                       int(notes_.size())),
                    QMessageBox::Ok, window());
    box.setInformativeText(notes_.mid(0, 5).join('\n'));
    box.setDetailedText(detailsText());
    box.exec();
}

}  // namespace weft::editor
