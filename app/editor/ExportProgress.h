#pragma once
// The progress dialog of a running export job (Export Animation…, Export Cache…): its bar
// follows the job, Cancel cancels it, and when the job ends the dialog and the job are deleted
// and `done` hears whether the file was written, whether the user cancelled, and the job's
// sentence for the user.

#include <QString>
#include <functional>

class QWidget;

namespace weft::editor {

class AnimationExportJob;

using ExportDone = std::function<void(bool written, bool cancelled, const QString& message)>;

// quiet: the dialog never shows (tests), the job still runs to its end.
void followExport(AnimationExportJob* job, QWidget* parent, const QString& title,
                  const QString& label, bool quiet, ExportDone done);

}  // namespace weft::editor
