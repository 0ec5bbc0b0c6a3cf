#include "ExportProgress.h"

#include "AnimationExportJob.h"

#include <QObject>
#include <QProgressDialog>

namespace weft::editor {

void followExport(AnimationExportJob* job, QWidget* parent, const QString& title,
                  const QString& label, bool quiet, ExportDone done) {
    auto* progress = new QProgressDialog(label, QObject::tr("Cancel"), 0, 1000, parent);
    progress->setWindowTitle(title);
    progress->setWindowModality(Qt::WindowModal);
    progress->setMinimumDuration(quiet ? 1000000 : 300);
    progress->setAutoClose(false);
    progress->setAutoReset(false);
    QObject::connect(job, &AnimationExportJob::progressed, progress,
                     [progress](double fraction) { progress->setValue(int(fraction * 1000)); });
    QObject::connect(progress, &QProgressDialog::canceled, job, &AnimationExportJob::cancel);
    QObject::connect(job, &AnimationExportJob::finished, parent,
                     [job, progress, done](bool written, const QString& message) {
                         const bool cancelled = progress->wasCanceled();
                         progress->deleteLater();
                         job->deleteLater();
                         done(written, cancelled, message);
                     });
}

}  // namespace weft::editor
