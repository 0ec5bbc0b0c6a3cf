#pragma once
// Runs the document's simulation on a worker thread at its fixed step, in real time.
//
// The worker takes the lock for a batch of steps (at most a few milliseconds of work), then
// publishes a ClothFrame and lets go. Everything else — panels reading parameters, undo
// commands, picking — touches the scene, its components or the cloth only inside locked(),
// that is between two steps. So edits reach the simulation between steps and the interface
// never waits longer than one batch.
//
// Every step is kept in the frame cache (FrameCache.h), the timeline's memory. The
// simulation is always at the frame the timeline shows: seek() restores a cached frame,
// playing from a frame before the last replays the cached frames that follow (they are what
// the simulation would compute again), and an edit there (discardFuture()) drops the later
// frames, so that the simulation goes on from that frame with the edit.

#include "ClothFrame.h"
#include "FrameCache.h"
#include "DragSpring.h"
#include "SceneDrawing.h"

#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace weft::editor {

struct SimulationStats {
    double time = 0;  // simulated seconds
    std::int64_t steps = 0;
    double stepsPerSecond = 0;  // measured over the last second of wall time
    double msPerStep = 0;       // wall time spent stepping, per step
    std::size_t particles = 0;
    std::size_t springs = 0;
    std::size_t tornSprings = 0;
    double maxStrain = 0;  // structural springs
    bool playing = false;
};

class SimulationController : public QObject {
    Q_OBJECT
public:
    explicit SimulationController(QObject* parent = nullptr);
    ~SimulationController() override;  // stops and joins the worker

    // Builds a simulation for the scene and makes it current. Throws BuildError or
    // ParameterError and keeps the current scene when the new one does not build. Pauses.
    void setScene(std::shared_ptr<Scene> scene);
    bool hasScene() const;

    // Runs f with the worker held between steps. The only way to touch the scene, its
    // components, the simulation or the cloth from another thread.
    template <class F>
    decltype(auto) locked(F&& f) const {
        const std::unique_lock<std::mutex> lock = holdWorker();
        return f();
    }
    // Inside locked() only.
    Scene& scene() const { return *scene_; }
    Simulation& simulation() const { return *simulation_; }

    bool isPlaying() const { return playing_; }
    void setPlaying(bool playing);
    void stepOnce();  // one step (pauses first)
    void reset();     // back to the initial cloth, time 0
    // Changes the scene with `change` (the cloth's description, the pins) and builds the
    // cloth anew from it, all between two steps; the simulation starts again at time 0. When
    // the new cloth does not build or a component refuses it, `revert` undoes the change, the
    // components are attached to the running cloth again and the error is thrown (BuildError,
    // ParameterError): the simulation goes on as it was.
    void rebuildCloth(const std::function<void(Scene&)>& change,
                      const std::function<void(Scene&)>& revert);
    // Re-attaches one component after a parameter that attach() reads changed (pins).
    void reattach(Component& component);
    // Publishes a new frame of the current state: after an edit made inside locked() (an
    // action), so that a paused view shows it.
    void refresh();

    // Grabbing a particle with the mouse until endDrag(). A free particle is pulled towards
    // the target by the drag spring (DragSpring.h) at every step, together with the patch of
    // cloth around it, and nothing moves while paused; a pinned particle is moved to the
    // target as a pin is (it stays pinned).
    void beginDrag(Index particle);
    void dragTo(const Vec3& target);
    void endDrag();
    std::optional<Index> draggedParticle() const;
    std::optional<Vec3> dragTarget() const;
    // The drag spring's force at the last step (zero without a drag or for a pinned particle).
    Vec3 dragForce() const;
    void setDragSpring(const DragSpringSettings& settings);
    DragSpringSettings dragSpring() const;

    // The latest frame (a copy) and figures; safe from any thread.
    ClothFrame frame() const;
    SimulationStats stats() const;

    void setThreads(int threads);

    // The timeline. Frame indices are the cache's (FrameCache::at).
    FrameCache& cache() { return cache_; }
    const FrameCache& cache() const { return cache_; }
    // The cache frame the simulation is at, or -1 when it runs on past a cache that stopped
    // taking frames.
    int cursor() const;
    // Takes the simulation to that frame of the cache (pausing first); false when there is
    // no such frame.
    bool seek(int index);
    void stepBack();  // one frame back (pauses)
    // An edit was made at the cursor: the frames after it go, and the cursor's frame becomes
    // the state as it is now (an action may have changed it), which the simulation goes on
    // from. EditorDocument calls it after every edit.
    void discardFuture();

    // Baking: steps as fast as the machine allows from the last cached frame towards
    // `endTime` for at most `budget` of wall time, every step into the cache.
    enum class BakeStatus { Running, Done, CacheFull, Failed };
    BakeStatus bakeBatch(double endTime, std::chrono::milliseconds budget, QString* failure);

Q_SIGNALS:
    void frameReady();  // queued to the receiver's thread
    void playingChanged(bool playing);
    // A step failed (the state became non-finite, or a component threw) and the simulation
    // paused; componentType names the component to blame, when there is one.
    void simulationFailed(const QString& message, const QString& componentType);

private:
    void workerLoop();
    void stepLocked();     // one step with the drag applied; mutex held
    void publishLocked();  // copies the cloth into frame_; mutex held
    void applyDragLocked();
    // Keeps the state just stepped to as the next frame of the cache; mutex held.
    void recordLocked(double stepsPerSecond);
    // Starts the cache over with the current state as its frame 0; mutex held.
    void restartCacheLocked();
    void restoreLocked(const CachedFrame& frame, int index);

    // The interface's hold on mutex_, announced first: the worker ends its batch and lets go
    // when someone waits, so the interface is served between two steps even when the
    // simulation runs behind. A plain lock could wait for minutes: the worker takes the mutex
    // back the moment it lets go whenever a batch is slower than the frame period.
    std::unique_lock<std::mutex> holdWorker() const {
        waiters_.fetch_add(1);
        std::unique_lock<std::mutex> lock(mutex_);
        waiters_.fetch_sub(1);
        return lock;
    }

    mutable std::mutex mutex_;  // the worker's, or the interface's through holdWorker()
    mutable std::atomic<int> waiters_{0};  // threads waiting in holdWorker()
    std::shared_ptr<Scene> scene_;
    std::unique_ptr<Simulation> simulation_;

    mutable std::mutex frameMutex_;
    ClothFrame frame_;
    SceneDrawing drawing_;
    SimulationStats stats_;
    std::uint64_t topologyVersion_ = 0;
    std::size_t lastSpringCount_ = 0, lastTriangleCount_ = 0;

    struct Drag {
        Index particle = -1;
        Vec3 target = Vec3::Zero();
        Real previousInvMass = 0;
        Vec3 force = Vec3::Zero();  // at the last step
        std::vector<Index> patch;   // the particles the spring pulls together (DragSpring.h)
    };
    std::optional<Drag> drag_;
    DragSpringSettings dragSpring_;

    FrameCache cache_;
    int cursor_ = -1;  // guarded by mutex_
    std::shared_ptr<const Cloth> restoredShape_;

    std::atomic<bool> playing_{false};
    std::atomic<bool> quit_{false};
    std::thread worker_;
};

}  // namespace weft::editor
