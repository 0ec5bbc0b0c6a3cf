#pragma once
// The Timeline dock: a time bar over the frame cache (FrameCache.h) with jump to start, step
// back, play/pause, step forward and jump to the last frame; dragging the bar shows the
// cached frame there (the simulation is taken to it: an edit made there goes on from it).
// Bake… simulates up to an end time as fast as possible into the cache (BakeJob.h), Export
// Cache… writes the cached frames through the exporters (AnimationExportJob.h), and the Cache
// menu sets the memory bound and what happens when it is reached (kept in the settings).

#include "AnimationExportJob.h"
#include "BakeJob.h"

#include <QPointer>
#include <QWidget>

class QLabel;
class QSlider;
class QToolButton;

namespace weft::editor {

class AnimationExportJob;
class EditorDocument;

class TimelineDock : public QWidget {
    Q_OBJECT
public:
    explicit TimelineDock(EditorDocument& document, QWidget* parent = nullptr);

    // Bake to `endTime` without the dialog: the job (it deletes itself once finished), with
    // a progress dialog whose Cancel stops it; quiet: no dialog shows.
    BakeJob* startBake(double endTime, bool quiet = false);
    // Export Cache without the dialog; null (and a message unless quiet) when the path
    // cannot take the export or the cache is empty.
    AnimationExportJob* startCacheExport(const AnimationExportSettings& settings, bool quiet = false);

    // Cancels a bake under way and waits for it: before the document goes.
    void stopBake();

    QSlider* slider() const { return slider_; }
    QAction* bakeAction() const { return bake_; }
    QAction* exportCacheAction() const { return exportCache_; }

    // The frame cache's settings, read at start and written when changed.
    static std::size_t savedLimit();
    static bool savedStopWhenFull();
    // Why the cache's bound is not the saved one (empty when it is): for the status bar.
    const QString& limitNote() const { return limitNote_; }

Q_SIGNALS:
    void statusMessage(const QString& message);

private:
    void updateBar();
    void bakeDialog();
    void exportCacheDialog();
    QToolButton* button(const QString& text, const QString& tip, const char* name);

    EditorDocument& document_;
    QString limitNote_;
    QSlider* slider_ = nullptr;
    QLabel* label_ = nullptr;
    QToolButton* play_ = nullptr;
    QAction* bake_ = nullptr;
    QAction* exportCache_ = nullptr;
    bool busy_ = false;  // a bake runs
    QPointer<BakeJob> bakeJob_;
};

}  // namespace weft::editor
