#include "BakeJob.h"

#include "SimulationController.h"

namespace weft::editor {

namespace {
// Each batch holds the simulation this long at most: the viewport and the panels are served
// between two batches.
constexpr auto kBatch = std::chrono::milliseconds(40);
}  // namespace

BakeJob::BakeJob(SimulationController& controller, double endTime, QObject* parent)
    : QObject(parent), controller_(controller), endTime_(endTime) {}

BakeJob::~BakeJob() {
    cancelled_ = true;
    if (thread_.joinable()) thread_.join();
}

void BakeJob::wait() {
    if (thread_.joinable()) thread_.join();
}

void BakeJob::start() {
    controller_.setPlaying(false);
    thread_ = std::thread([this] { run(); });
}

void BakeJob::run() {
    const auto lastTime = [this] {
        const auto last = controller_.cache().last();
        return last ? last->stats.time : 0.0;
    };
    const double from = lastTime();
    const double span = std::max(1e-12, endTime_ - from);
    QString failure;
    for (;;) {
        if (cancelled_) {
            Q_EMIT finished(false, tr("Bake cancelled at t = %1 s; the frames baked so far stay "
                                      "in the cache.")
                                       .arg(lastTime(), 0, 'f', 3));
            return;
        }
        const auto status = controller_.bakeBatch(endTime_, kBatch, &failure);
        Q_EMIT progressed(std::clamp((lastTime() - from) / span, 0.0, 1.0));
        switch (status) {
        case SimulationController::BakeStatus::Running: continue;
        case SimulationController::BakeStatus::Done:
            Q_EMIT finished(true, tr("Baked to t = %1 s: %2.")
                                      .arg(lastTime(), 0, 'f', 3)
                                      .arg(controller_.cache().describe()));
            return;
        case SimulationController::BakeStatus::CacheFull:
            Q_EMIT finished(false, tr("Bake stopped at t = %1 s: the frame cache is full and set "
                                      "to stop (%2).")
                                       .arg(lastTime(), 0, 'f', 3)
                                       .arg(formatBytes(controller_.cache().limit())));
            return;
        case SimulationController::BakeStatus::Failed:
            Q_EMIT finished(false, tr("Bake stopped: %1").arg(failure));
            return;
        }
    }
}

}  // namespace weft::editor
