#include "TimelineDock.h"

#include "AnimationExportJob.h"
#include "BakeJob.h"
#include "EditorDocument.h"
#include "ExportAnimationDialog.h"
#include "ExportProgress.h"

#include <weft/AnimationRecording.h>
#include <weft/MemoryBudget.h>
#include <weft/SceneIO.h>

#include <algorithm>

#include <QAction>
#include <QActionGroup>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

namespace weft::editor {

namespace {
const char* kLimitKey = "frameCache/limitMiB";
const char* kStopKey = "frameCache/stopWhenFull";
constexpr std::size_t kMiB = std::size_t(1) << 20;
}  // namespace

std::size_t TimelineDock::savedLimit() {
    const qulonglong mib =
        QSettings().value(kLimitKey, qulonglong(FrameCache::kDefaultLimit / kMiB)).toULongLong();
    return std::size_t(std::max<qulonglong>(1, mib)) * kMiB;
}

bool TimelineDock::savedStopWhenFull() { return QSettings().value(kStopKey, false).toBool(); }

QToolButton* TimelineDock::button(const QString& text, const QString& tip, const char* name) {
    auto* b = new QToolButton(this);
    b->setText(text);
    b->setToolTip(tip);
    b->setObjectName(name);
    b->setFocusPolicy(Qt::NoFocus);  // the keys stay with the viewport
    b->setAutoRaise(true);
    return b;
}

TimelineDock::TimelineDock(EditorDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
    SimulationController& controller = document_.controller();
    // A saved bound the machine cannot give (a smaller machine than the one that saved it,
    // or a WEFT_MEMORY_LIMIT) is lowered, and limitNote() says so.
    const std::size_t saved = savedLimit(), largest = largestCacheLimit();
    controller.cache().setLimit(std::min(saved, largest));
    if (saved > largest)
        limitNote_ = tr("Frame cache: the saved bound of %1 is more than half of the memory "
                        "this machine gives (%2); the bound is %3 instead")
                         .arg(formatBytes(saved), formatBytes(std::size_t(availableMemoryBytes())),
                              formatBytes(largest));
    controller.cache().setWhenFull(savedStopWhenFull() ? FrameCache::WhenFull::Stop
                                                       : FrameCache::WhenFull::DropOldest);

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    QToolButton* start = button(tr("Start"), tr("Jump to start"), "timelineStart");
    start->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
    QToolButton* back = button(tr("Back"), tr("Step back one frame"), "timelineBack");
    back->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
    play_ = button(tr("Play"), tr("Play / pause (Space)"), "timelinePlay");
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    play_->setCheckable(true);
    QToolButton* forward = button(tr("Forward"), tr("Step forward one frame"), "timelineForward");
    forward->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    QToolButton* end = button(tr("End"), tr("Jump to the last frame"), "timelineEnd");
    end->setIcon(style()->standardIcon(QStyle::SP_MediaSkipForward));
    for (QToolButton* b : {start, back, play_, forward, end}) layout->addWidget(b);

    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName("timelineSlider");
    slider_->setFocusPolicy(Qt::NoFocus);
    slider_->setRange(0, 0);
    layout->addWidget(slider_, 1);
    label_ = new QLabel(this);
    label_->setMinimumWidth(220);
    layout->addWidget(label_);

    bake_ = new QAction(tr("&Bake…"), this);
    bake_->setToolTip(tr("Simulate up to an end time as fast as possible into the cache"));
    exportCache_ = new QAction(tr("Export &Cache…"), this);
    exportCache_->setToolTip(tr("Write the cached frames through the exporters"));
    QToolButton* bakeButton = button(QString(), QString(), "timelineBake");
    bakeButton->setDefaultAction(bake_);
    QToolButton* exportButton = button(QString(), QString(), "timelineExport");
    exportButton->setDefaultAction(exportCache_);
    layout->addWidget(bakeButton);
    layout->addWidget(exportButton);

    // The cache's bound and its policy.
    QToolButton* cacheButton =
        button(tr("Cache"), tr("The frame cache's memory bound"), "timelineCache");
    cacheButton->setPopupMode(QToolButton::InstantPopup);
    auto* menu = new QMenu(cacheButton);
    auto* limits = new QActionGroup(menu);
    for (std::size_t mib : {64, 256, 512, 1024, 2048, 4096, 8192}) {
        const bool fits = mib * kMiB <= largest;
        QAction* a = menu->addAction(
            fits ? formatBytes(mib * kMiB)
                 : tr("%1 (more than half of this machine's memory)").arg(formatBytes(mib * kMiB)));
        a->setEnabled(fits);
        a->setCheckable(true);
        a->setChecked(controller.cache().limit() == mib * kMiB);
        limits->addAction(a);
        connect(a, &QAction::triggered, this, [this, mib] {
            QSettings().setValue(kLimitKey, qulonglong(mib));
            document_.controller().cache().setLimit(mib * kMiB);
            updateBar();
        });
    }
    menu->addSeparator();
    auto* policies = new QActionGroup(menu);
    QAction* drop = menu->addAction(tr("When Full, Drop the Oldest Frames"));
    QAction* stop = menu->addAction(tr("When Full, Stop Recording"));
    for (QAction* a : {drop, stop}) {
        a->setCheckable(true);
        policies->addAction(a);
    }
    (savedStopWhenFull() ? stop : drop)->setChecked(true);
    connect(drop, &QAction::triggered, this, [this] {
        QSettings().setValue(kStopKey, false);
        document_.controller().cache().setWhenFull(FrameCache::WhenFull::DropOldest);
    });
    connect(stop, &QAction::triggered, this, [this] {
        QSettings().setValue(kStopKey, true);
        document_.controller().cache().setWhenFull(FrameCache::WhenFull::Stop);
    });
    cacheButton->setMenu(menu);
    layout->addWidget(cacheButton);

    connect(start, &QToolButton::clicked, this, [this] { document_.controller().seek(0); });
    connect(back, &QToolButton::clicked, this, [this] { document_.controller().stepBack(); });
    connect(forward, &QToolButton::clicked, this, [this] { document_.controller().stepOnce(); });
    connect(end, &QToolButton::clicked, this,
            [this] { document_.controller().seek(document_.controller().cache().size() - 1); });
    connect(play_, &QToolButton::toggled, this,
            [this](bool on) { document_.controller().setPlaying(on); });
    connect(&controller, &SimulationController::playingChanged, this, [this](bool on) {
        const QSignalBlocker blocker(play_);
        play_->setChecked(on);
        play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    connect(slider_, &QSlider::valueChanged, this, [this](int value) {
        if (value != document_.controller().cursor()) document_.controller().seek(value);
    });
    connect(&controller, &SimulationController::frameReady, this, &TimelineDock::updateBar);
    connect(bake_, &QAction::triggered, this, &TimelineDock::bakeDialog);
    connect(exportCache_, &QAction::triggered, this, &TimelineDock::exportCacheDialog);
    updateBar();
}

void TimelineDock::updateBar() {
    const FrameCache& cache = document_.controller().cache();
    const int frames = cache.size();
    const int cursor = document_.controller().cursor();
    {
        const QSignalBlocker blocker(slider_);
        slider_->setRange(0, std::max(0, frames - 1));
        slider_->setValue(cursor < 0 ? frames - 1 : cursor);
    }
    const auto shown = cache.at(cursor < 0 ? frames - 1 : cursor);
    const auto last = cache.last();
    label_->setText(shown && last
                        ? tr("t = %1 s   frame %2 / %3%4")
                              .arg(shown->stats.time, 0, 'f', 3)
                              .arg((cursor < 0 ? frames - 1 : cursor) + cache.droppedFrames())
                              .arg(frames - 1 + cache.droppedFrames())
                              .arg(cursor < 0 ? tr("   (running past the cache)") : QString())
                        : tr("no frames"));
}

BakeJob* TimelineDock::startBake(double endTime, bool quiet) {
    if (busy_ || !document_.hasScene()) return nullptr;
    auto* job = new BakeJob(document_.controller(), endTime, this);
    auto* progress = new QProgressDialog(tr("Baking to t = %1 s…").arg(endTime, 0, 'f', 2),
                                         tr("Cancel"), 0, 1000, this);
    progress->setWindowTitle(tr("Bake"));
    progress->setWindowModality(Qt::WindowModal);
    progress->setMinimumDuration(quiet ? 1000000 : 300);
    progress->setAutoClose(false);
    progress->setAutoReset(false);
    connect(job, &BakeJob::progressed, progress,
            [progress](double fraction) { progress->setValue(int(fraction * 1000)); });
    connect(progress, &QProgressDialog::canceled, job, &BakeJob::cancel);
    connect(job, &BakeJob::finished, this, [this, job, progress](bool, const QString& message) {
        busy_ = false;
        progress->deleteLater();
        job->deleteLater();
        updateBar();
        Q_EMIT statusMessage(message);
    });
    busy_ = true;
    bakeJob_ = job;
    job->start();
    return job;
}

void TimelineDock::stopBake() {
    if (!bakeJob_) return;
    bakeJob_->cancel();
    bakeJob_->wait();
}

void TimelineDock::bakeDialog() {
    const auto last = document_.controller().cache().last();
    const double from = last ? last->stats.time : 0.0;
    bool ok = false;
    const double end = QInputDialog::getDouble(
        this, tr("Bake"), tr("Simulate from %1 s into the cache up to (s):").arg(from, 0, 'f', 3),
        from + 5.0, from, 1e6, 3, &ok);
    if (ok) startBake(end);
}

AnimationExportJob* TimelineDock::startCacheExport(const AnimationExportSettings& settings,
                                                   bool quiet) {
    std::vector<std::shared_ptr<const SimulationSnapshot>> frames;
    for (const CachedFrame& frame : document_.controller().cache().frames())
        frames.push_back(frame.snapshot);
    const auto fail = [&](const QString& message) {
        if (!quiet) QMessageBox::warning(this, tr("Export Cache"), message);
        return nullptr;
    };
    if (frames.empty()) return fail(tr("The cache holds no frames."));
    std::string yaml, sceneFile;
    AnimationExportSettings withTexture = settings;
    document_.controller().locked([&] {
        yaml = sceneToYaml(document_.scene());
        withTexture.options.texture = sceneTexture(document_.scene());
        sceneFile = document_.filePath().isEmpty()
                        ? (document_.scene().baseDirectory() / "untitled.yaml").string()
                        : document_.filePath().toStdString();
    });
    auto* job = new AnimationExportJob(document_.registry(), std::move(yaml), std::move(sceneFile),
                                       std::move(frames), withTexture, this);
    try {
        job->start();
    } catch (const std::exception& e) {
        delete job;
        return fail(QString::fromUtf8(e.what()));
    }
    followExport(job, this, tr("Export Cache"),
                 tr("Exporting the cache to %1…")
                     .arg(QString::fromStdString(settings.path.filename().string())),
                 quiet, [this, quiet](bool written, bool cancelled, const QString& message) {
                     Q_EMIT statusMessage(message);
                     if (!written && !cancelled && !quiet)
                         QMessageBox::warning(this, tr("Export Cache"), message);
                 });
    return job;
}

void TimelineDock::exportCacheDialog() {
    const FrameCache& cache = document_.controller().cache();
    const auto first = cache.at(0);
    const auto last = cache.last();
    if (!first || !last) return;
    const QString scenePath = document_.filePath();
    const QString suggested = scenePath.isEmpty() ? QDir::home().filePath("cache")
                                                  : QFileInfo(scenePath).path() + "/" +
                                                        QFileInfo(scenePath).completeBaseName();
    ExportAnimationDialog dialog(suggested, this);
    dialog.setWindowTitle(tr("Export Cache"));
    dialog.startBox()->setValue(first->stats.time);
    dialog.endBox()->setValue(last->stats.time);
    if (dialog.exec() == QDialog::Accepted) startCacheExport(dialog.settings());
}

}  // namespace weft::editor
