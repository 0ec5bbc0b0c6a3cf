#pragma once
// The timeline's memory: every simulated step kept as a SimulationSnapshot (the whole state,
// to show it again or to go on from it bit for bit) with the figures the plots draw
// (FrameStats, measured as `weft run --stats` measures them).
//
// Its memory is bounded (limit(), a setting, 1 GiB by default). When a new frame would pass
// the bound, the cache either drops its oldest frames (the timeline then starts later) or
// stops taking frames (the simulation goes on, unrecorded, until frames are discarded);
// describe() says which for the status bar. Frames share what did not change from the one
// before (SimulationSnapshot::bytesBeyond), so a cloth that neither tears nor changes costs
// about its positions, velocities and inverse masses per frame.
//
// Safe from any thread: every call takes the cache's own lock.

#include <weft/FrameStats.h>
#include <weft/SimulationSnapshot.h>

#include <QString>

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace weft::editor {

struct CachedFrame {
    std::shared_ptr<const SimulationSnapshot> snapshot;
    FrameStats stats;
    double stepsPerSecond = 0;  // the simulation's rate when the frame was made
    std::size_t bytes = 0;      // held by this frame beyond what the frame before it shares
};

class FrameCache {
public:
    enum class WhenFull { DropOldest, Stop };
    static constexpr std::size_t kDefaultLimit = std::size_t(1) << 30;  // 1 GiB

    void setLimit(std::size_t bytes);
    std::size_t limit() const;
    void setWhenFull(WhenFull policy);
    WhenFull whenFull() const;

    // Adds a frame after the last one. False when the cache is full and stopped: the frame
    // is not kept. With DropOldest, the oldest frames go until the new one fits (the newest
    // frame is always kept).
    bool append(std::shared_ptr<const SimulationSnapshot> snapshot, const FrameStats& stats,
                double stepsPerSecond);
    // Puts a new state in place of the last frame (an edit changed it).
    void replaceLast(std::shared_ptr<const SimulationSnapshot> snapshot, const FrameStats& stats);
    // Keeps frames 0..index, drops the later ones, and takes frames again if it had stopped.
    void truncateAfter(int index);
    void clear();

    int size() const;
    bool empty() const { return size() == 0; }
    std::optional<CachedFrame> at(int index) const;
    std::optional<CachedFrame> last() const;
    // The frames' figures, and their snapshots, from `first` on.
    std::vector<CachedFrame> frames(int first = 0) const;
    // The index of the frame of that step, or -1.
    int indexOfStep(std::int64_t step) const;

    std::size_t bytes() const;
    bool stopped() const;       // a frame was refused since the last truncation or clear
    int droppedFrames() const;  // dropped at the front since the last clear
    // Changes whenever frames go (dropped, truncated, cleared), not when one is added: a
    // view that keeps a copy of the frames reads them all again when it changed.
    std::uint64_t revision() const;

    // One line for the status bar: frames, time span, memory against the bound, and what
    // happens when it is full (or has happened).
    QString describe() const;

private:
    void dropFrontLocked();

    mutable std::mutex mutex_;
    std::deque<CachedFrame> frames_;
    std::size_t bytes_ = 0;
    std::size_t limit_ = kDefaultLimit;
    WhenFull whenFull_ = WhenFull::DropOldest;
    bool stopped_ = false;
    int dropped_ = 0;
    std::uint64_t revision_ = 0;
};

// "1.0 GiB", "256 MiB", "12.3 KiB".
QString formatBytes(std::size_t bytes);

// The largest bound the cache may take: half of what this process may use
// (weft::availableMemoryBytes), the other half left to the simulation, the views and Qt. A
// bound above it is refused up front: a cache that fills it would take the machine down.
std::size_t largestCacheLimit();

}  // namespace weft::editor
