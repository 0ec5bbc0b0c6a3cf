#pragma once
// The dialog the editor shows at start when it finds the recovery file of an editor that did
// not close normally (MainWindow::offerRecovery): "Recover Scene", with the scene's name, its
// file, when the file was written and the simulated time then, and three answers: Recover
// (open it), Discard (delete the file), Later (keep the file for the next start and open the
// editor as usual; closing the dialog is Later too).

#include "RecoveryFile.h"

#include <QMessageBox>

class QPushButton;

namespace weft::editor {

enum class RecoveryChoice { Recover, Discard, Later };

class RecoveryDialog : public QMessageBox {
    Q_OBJECT
public:
    // `record` is null for a file that cannot be read; `problem` then says why, and Recover
    // only repeats it.
    RecoveryDialog(const QString& path, const RecoveryRecord* record, const QString& problem,
                   QWidget* parent = nullptr);

    // The answer once exec() returned.
    RecoveryChoice choice() const;

    QPushButton* recoverButton() const { return recover_; }
    QPushButton* discardButton() const { return discard_; }
    QPushButton* laterButton() const { return later_; }

    // What the dialog says of a record: its name and file, when it was written (local time)
    // and the simulated time.
    static QString describe(const RecoveryRecord& record);

private:
    QPushButton* recover_ = nullptr;
    QPushButton* discard_ = nullptr;
    QPushButton* later_ = nullptr;
};

}  // namespace weft::editor
