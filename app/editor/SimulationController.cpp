#include "SimulationController.h"

#include <weft/FrameStats.h>
#include <weft/Stats.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace weft::editor {

namespace {

using Clock = std::chrono::steady_clock;

// A batch of steps holds the lock for at most this long, so that the interface never waits
// longer; a cloth too large for real time then runs slower than real time instead.
constexpr auto kBatchBudget = std::chrono::milliseconds(12);
// Frames are published about this often.
constexpr auto kFramePeriod = std::chrono::milliseconds(16);
// Wall time beyond this per batch is not caught up (after a pause or a slow frame).
constexpr double kMaxCatchUp = 0.1;

}  // namespace

std::vector<Real> vertexStrain(const ClothFrame& frame, std::size_t vertexCount) {
    std::vector<Real> strain(vertexCount, Real(0));
    for (std::size_t s = 0; s < frame.springs.size() && s < frame.springStrain.size(); ++s) {
        const Real value = std::abs(frame.springStrain[s]);
        for (Index v : frame.springs[s])
            if (std::size_t(v) < vertexCount) strain[v] = std::max(strain[v], value);
    }
    return strain;
}

SimulationController::SimulationController(QObject* parent) : QObject(parent) {
    worker_ = std::thread([this] { workerLoop(); });
}

SimulationController::~SimulationController() {
    quit_ = true;
    if (worker_.joinable()) worker_.join();
}

void SimulationController::setScene(std::shared_ptr<Scene> scene) {
    // Built outside the lock: a large cloth takes a while, and a scene that does not build
    // throws here, before anything of the current one changed.
    auto simulation = std::make_unique<Simulation>(*scene);
    setPlaying(false);
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        simulation_ = std::move(simulation);
        scene_ = std::move(scene);
        drag_.reset();
        ++topologyVersion_;
        restartCacheLocked();
        publishLocked();
    }
    Q_EMIT frameReady();
}

bool SimulationController::hasScene() const {
    const std::unique_lock<std::mutex> lock = holdWorker();
    return simulation_ != nullptr;
}

void SimulationController::setPlaying(bool playing) {
    if (playing_.exchange(playing) != playing) Q_EMIT playingChanged(playing);
}

void SimulationController::stepOnce() {
    setPlaying(false);
    std::optional<std::pair<QString, QString>> failure;  // the message and the component's type
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!simulation_) return;
        try {
            stepLocked();
        } catch (const SimulationError& e) {
            failure.emplace(QString::fromStdString(e.what()),
                            QString::fromStdString(e.componentType()));
        }
        publishLocked();
    }
    // Signalled with the lock released: a slot may show a dialog, whose event loop runs the
    // interface's timers, and those ask the controller for its cursor and its frame.
    if (failure) {
        Q_EMIT simulationFailed(failure->first, failure->second);
        return;
    }
    Q_EMIT frameReady();
}

void SimulationController::reset() {
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!simulation_) return;
        simulation_->reset();
        drag_.reset();
        ++topologyVersion_;
        restartCacheLocked();
        publishLocked();
    }
    Q_EMIT frameReady();
}

void SimulationController::rebuildCloth(const std::function<void(Scene&)>& change,
                                        const std::function<void(Scene&)>& revert) {
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!simulation_) return;
        change(*scene_);
        try {
            simulation_->rebuild();  // replaces the running cloth only once all attached
        } catch (...) {
            revert(*scene_);
            // The components were attached to the cloth that was refused; the running one
            // took them before the change, so it takes them again.
            simulation_->reattach();
            throw;
        }
        drag_.reset();
        ++topologyVersion_;
        restartCacheLocked();
        publishLocked();
    }
    Q_EMIT frameReady();
}

void SimulationController::reattach(Component& component) {
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!simulation_) return;
        component.attach(simulation_->cloth());
        publishLocked();
    }
    Q_EMIT frameReady();
}

void SimulationController::refresh() {
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!simulation_) return;
        publishLocked();
    }
    Q_EMIT frameReady();
}

void SimulationController::beginDrag(Index particle) {
    const std::unique_lock<std::mutex> lock = holdWorker();
    if (!simulation_ || particle < 0 ||
        std::size_t(particle) >= simulation_->cloth().particleCount())
        return;
    // A drag changes the state: what followed this frame is another future.
    if (cursor_ >= 0) cache_.truncateAfter(cursor_);
    Cloth& cloth = simulation_->cloth();
    drag_ = Drag{particle, cloth.x[particle], cloth.invMass[particle], Vec3::Zero(),
                 dragPatch(cloth, particle, dragSpring_.maxForce, simulation_->timeStep())};
}

void SimulationController::dragTo(const Vec3& target) {
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!drag_ || !target.allFinite()) return;
        drag_->target = target;
        // While paused a pin follows at once, so the user sees it move; a free particle
        // waits for the simulation to pull it.
        if (!playing_ && drag_->previousInvMass == 0) {
            applyDragLocked();
            publishLocked();
        }
    }
    Q_EMIT frameReady();
}

void SimulationController::endDrag() {
    const std::unique_lock<std::mutex> lock = holdWorker();
    drag_.reset();
}

std::optional<Index> SimulationController::draggedParticle() const {
    const std::unique_lock<std::mutex> lock = holdWorker();
    if (!drag_) return std::nullopt;
    return drag_->particle;
}

std::optional<Vec3> SimulationController::dragTarget() const {
    const std::unique_lock<std::mutex> lock = holdWorker();
    if (!drag_) return std::nullopt;
    return drag_->target;
}

Vec3 SimulationController::dragForce() const {
    const std::unique_lock<std::mutex> lock = holdWorker();
    return drag_ ? drag_->force : Vec3(Vec3::Zero());
}

void SimulationController::setDragSpring(const DragSpringSettings& settings) {
    const std::unique_lock<std::mutex> lock = holdWorker();
    dragSpring_ = settings.clamped();
}

DragSpringSettings SimulationController::dragSpring() const {
    const std::unique_lock<std::mutex> lock = holdWorker();
    return dragSpring_;
}

void SimulationController::applyDragLocked() {
    if (!drag_ || !simulation_) return;
    Cloth& cloth = simulation_->cloth();
    const Index p = drag_->particle;
    if (std::size_t(p) >= cloth.particleCount()) return;
    if (cloth.invMass[p] == 0) {
        // A pin (held before the grab, or pinned since): moved as the pin keys move one.
        cloth.x[p] = drag_->target;
        cloth.v[p].setZero();
        drag_->force.setZero();
        return;
    }
    // The patch moves as one under the spring: its mass and mean velocity.
    double mass = 0;
    Vec3 momentum = Vec3::Zero();
    for (Index j : drag_->patch) {
        if (std::size_t(j) >= cloth.particleCount() || cloth.invMass[j] == 0) continue;
        mass += cloth.mass[j];
        momentum += cloth.mass[j] * cloth.v[j];
    }
    if (!(mass > 0)) return;
    const Real h = static_cast<Real>(simulation_->timeStep());
    const Vec3 velocity = momentum / static_cast<Real>(mass);
    const Vec3 force = dragSpringForce(cloth.x[p], velocity, drag_->target, static_cast<Real>(mass),
                                       h, dragSpring_);
    const Vec3 dv = (h / static_cast<Real>(mass)) * force;
    for (Index j : drag_->patch)
        if (std::size_t(j) < cloth.particleCount() && cloth.invMass[j] != 0) cloth.v[j] += dv;
    drag_->force = force;
}

void SimulationController::stepLocked() {
    // Before the last frame, the next one is already known: the step it took.
    if (cursor_ >= 0 && cursor_ + 1 < cache_.size()) {
        if (const auto next = cache_.at(cursor_ + 1)) {
            restoreLocked(*next, cursor_ + 1);
            return;
        }
    }
    applyDragLocked();
    simulation_->step();
    double rate;
    {
        std::lock_guard<std::mutex> frameLock(frameMutex_);
        rate = stats_.stepsPerSecond;
    }
    recordLocked(rate);
}

void SimulationController::recordLocked(double stepsPerSecond) {
    if (cursor_ < 0) return;  // past a cache that stopped taking frames
    const auto last = cache_.last();
    auto snapshot =
        std::make_shared<const SimulationSnapshot>(simulation_->snapshot(last ? last->snapshot.get()
                                                                              : nullptr));
    if (cache_.append(std::move(snapshot), measureFrame(*simulation_), stepsPerSecond))
        cursor_ = cache_.size() - 1;
    else
        cursor_ = -1;
}

void SimulationController::restartCacheLocked() {
    cache_.clear();
    cursor_ = 0;
    restoredShape_.reset();
    auto snapshot = std::make_shared<const SimulationSnapshot>(simulation_->snapshot());
    cache_.append(std::move(snapshot), measureFrame(*simulation_), 0.0);
}

void SimulationController::restoreLocked(const CachedFrame& frame, int index) {
    simulation_->restore(*frame.snapshot);
    cursor_ = index;
    // Another shape (springs before tearing): the renderers take the new topology.
    if (frame.snapshot->shape != restoredShape_) ++topologyVersion_;
    restoredShape_ = frame.snapshot->shape;
}

int SimulationController::cursor() const {
    const std::unique_lock<std::mutex> lock = holdWorker();
    return cursor_;
}

bool SimulationController::seek(int index) {
    setPlaying(false);
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        const auto frame = cache_.at(index);
        if (!simulation_ || !frame) return false;
        drag_.reset();
        restoreLocked(*frame, index);
        ++topologyVersion_;
        publishLocked();
    }
    Q_EMIT frameReady();
    return true;
}

void SimulationController::stepBack() {
    const int at = cursor();
    seek(at < 0 ? cache_.size() - 1 : std::max(0, at - 1));
}

void SimulationController::discardFuture() {
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!simulation_) return;
        // Past a cache that stopped taking frames nothing recorded follows the state.
        if (cursor_ >= 0) {
            cache_.truncateAfter(cursor_);
            const auto before = cursor_ > 0 ? cache_.at(cursor_ - 1) : std::nullopt;
            auto snapshot = std::make_shared<const SimulationSnapshot>(
                simulation_->snapshot(before ? before->snapshot.get() : nullptr));
            cache_.replaceLast(std::move(snapshot), measureFrame(*simulation_));
            cursor_ = cache_.size() - 1;
        }
        publishLocked();
    }
    Q_EMIT frameReady();
}

SimulationController::BakeStatus SimulationController::bakeBatch(double endTime,
                                                                 std::chrono::milliseconds budget,
                                                                 QString* failure) {
    BakeStatus status = BakeStatus::Running;
    {
        const std::unique_lock<std::mutex> lock = holdWorker();
        if (!simulation_) return BakeStatus::Done;
        if (cursor_ < 0) return BakeStatus::CacheFull;
        // From the last frame: the frames before it stay as they are.
        if (cursor_ + 1 < cache_.size())
            if (const auto last = cache_.last()) restoreLocked(*last, cache_.size() - 1);
        const double dt = simulation_->timeStep();
        const auto start = Clock::now();
        int taken = 0;
        while (status == BakeStatus::Running) {
            if (!(dt > 0) || simulation_->time() + 0.5 * dt >= endTime) {
                status = BakeStatus::Done;
                break;
            }
            try {
                applyDragLocked();
                simulation_->step();
            } catch (const SimulationError& e) {
                if (failure) *failure = QString::fromStdString(e.what());
                status = BakeStatus::Failed;
                break;
            }
            ++taken;
            const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            recordLocked(elapsed > 0 ? taken / elapsed : 0.0);
            if (cursor_ < 0) status = BakeStatus::CacheFull;
            if (Clock::now() - start > budget || waiters_.load() > 0) break;
        }
        publishLocked();
    }
    Q_EMIT frameReady();
    return status;
}

void SimulationController::publishLocked() {
    const Cloth& cloth = simulation_->cloth();
    const bool topologyChanged =
        cloth.springs.size() != lastSpringCount_ || cloth.triangles.size() != lastTriangleCount_;
    if (topologyChanged) ++topologyVersion_;
    lastSpringCount_ = cloth.springs.size();
    lastTriangleCount_ = cloth.triangles.size();

    std::lock_guard<std::mutex> frameLock(frameMutex_);
    ClothFrame& frame = frame_;
    frame.positions = cloth.x;
    frame.uv = cloth.uv;
    frame.pinned.resize(cloth.particleCount());
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        frame.pinned[p] = cloth.invMass[p] == 0 ? 1 : 0;
    if (frame.topologyVersion != topologyVersion_) {
        frame.triangles = cloth.triangles.v;
        frame.seamSurface =
            cloth.triangles.cornerUV.empty() ? TexturedSurface{} : texturedSurface(cloth);
        frame.springs.resize(cloth.springs.size());
        for (std::size_t s = 0; s < cloth.springs.size(); ++s)
            frame.springs[s] = {cloth.springs.i[s], cloth.springs.j[s]};
        frame.topologyVersion = topologyVersion_;
    }
    frame.springStrain.resize(cloth.springs.size());
    for (std::size_t s = 0; s < cloth.springs.size(); ++s)
        frame.springStrain[s] =
            cloth.springs.kind[s] == SpringKind::Structural ? cloth.strain(s) : Real(0);
    drawing_.gather(*scene_, cloth, frame.surfaces, frame.overlay);
    frame.time = simulation_->time();
    frame.steps = simulation_->steps();

    const ClothStats measured = measure(cloth);
    stats_.time = simulation_->time();
    stats_.steps = simulation_->steps();
    stats_.particles = cloth.particleCount();
    stats_.springs = cloth.springs.size();
    stats_.tornSprings = measured.tornSprings;
    stats_.maxStrain = measured.maxStrain;
}

ClothFrame SimulationController::frame() const {
    std::lock_guard<std::mutex> lock(frameMutex_);
    return frame_;
}

SimulationStats SimulationController::stats() const {
    std::lock_guard<std::mutex> lock(frameMutex_);
    SimulationStats copy = stats_;
    copy.playing = playing_;
    return copy;
}

void SimulationController::setThreads(int threads) {
    const std::unique_lock<std::mutex> lock = holdWorker();
    if (simulation_) simulation_->setThreads(threads);
}

void SimulationController::workerLoop() {
    double carried = 0;  // simulated time owed to the wall clock
    auto last = Clock::now();
    auto windowStart = last;  // steps-per-second window
    std::int64_t windowSteps = 0;
    double windowBusy = 0;  // seconds spent stepping in the window
    while (!quit_) {
        const auto batchStart = Clock::now();
        if (!playing_) {
            last = batchStart;
            carried = 0;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            continue;
        }
        carried = std::min(carried + std::chrono::duration<double>(batchStart - last).count(),
                           kMaxCatchUp);
        last = batchStart;
        int taken = 0;
        QString failure, failedType;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (simulation_) {
                const double dt = simulation_->timeStep();
                try {
                    while (carried >= dt && playing_) {
                        stepLocked();
                        carried -= dt;
                        ++taken;
                        if (Clock::now() - batchStart > kBatchBudget) {
                            carried = 0;  // cannot keep up: run slower than real time
                            break;
                        }
                        if (waiters_.load() > 0) break;  // the interface is waiting
                    }
                } catch (const SimulationError& e) {
                    failure = QString::fromStdString(e.what());
                    failedType = QString::fromStdString(e.componentType());
                }
                publishLocked();
            }
        }
        const auto batchEnd = Clock::now();
        windowSteps += taken;
        windowBusy += std::chrono::duration<double>(batchEnd - batchStart).count();
        const double window = std::chrono::duration<double>(batchEnd - windowStart).count();
        if (window >= 1.0) {
            std::lock_guard<std::mutex> frameLock(frameMutex_);
            stats_.stepsPerSecond = double(windowSteps) / window;
            stats_.msPerStep = windowSteps ? 1000.0 * windowBusy / double(windowSteps) : 0.0;
            windowStart = batchEnd;
            windowSteps = 0;
            windowBusy = 0;
        }
        if (!failure.isEmpty()) {
            setPlaying(false);
            Q_EMIT simulationFailed(failure, failedType);
        }
        Q_EMIT frameReady();
        const auto elapsed = batchEnd - batchStart;
        if (elapsed < kFramePeriod) std::this_thread::sleep_for(kFramePeriod - elapsed);
        // Whoever waits for the lock gets it before the next batch.
        while (waiters_.load() > 0 && !quit_) std::this_thread::yield();
    }
}

}  // namespace weft::editor
