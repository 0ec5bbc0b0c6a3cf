#include "RecoveryDialog.h"

#include <QDir>
#include <QLocale>
#include <QPushButton>

namespace weft::editor {

RecoveryDialog::RecoveryDialog(const QString& path, const RecoveryRecord* record,
                               const QString& problem, QWidget* parent)
    : QMessageBox(parent) {
    setWindowTitle(tr("Recover Scene"));
    setIcon(record ? QMessageBox::Question : QMessageBox::Warning);
    if (record) {
        setText(tr("The editor did not close normally. A copy of the scene it had open was "
                   "kept: recover it?"));
        setInformativeText(describe(*record));
    } else {
        setText(tr("The editor did not close normally, but the copy of the scene it kept cannot "
                   "be read."));
        setInformativeText(problem);
    }
    setDetailedText(tr("Recovery file: %1").arg(QDir::toNativeSeparators(path)));
    recover_ = addButton(tr("Recover"), QMessageBox::AcceptRole);
    discard_ = addButton(tr("Discard"), QMessageBox::DestructiveRole);
    later_ = addButton(tr("Later"), QMessageBox::RejectRole);
    recover_->setToolTip(tr("Open the recovered scene, modified, with its edits and pins"));
    discard_->setToolTip(tr("Delete the recovery file"));
    later_->setToolTip(tr("Keep the recovery file for the next start"));
    setDefaultButton(record ? recover_ : later_);
    setEscapeButton(later_);
}

RecoveryChoice RecoveryDialog::choice() const {
    if (clickedButton() == recover_) return RecoveryChoice::Recover;
    if (clickedButton() == discard_) return RecoveryChoice::Discard;
    return RecoveryChoice::Later;
}

QString RecoveryDialog::describe(const RecoveryRecord& record) {
    const QString name = record.sceneName.isEmpty() ? record.displayName : record.sceneName;
    const QString file =
        record.filePath.isEmpty() ? tr("untitled") : QDir::toNativeSeparators(record.filePath);
    return tr("Scene: %1 (%2)\nWritten: %3\nSimulated time: %4 s")
        .arg(name, file, QLocale().toString(record.written.toLocalTime(), QLocale::LongFormat))
        .arg(record.time, 0, 'f', 3);
}

}  // namespace weft::editor
