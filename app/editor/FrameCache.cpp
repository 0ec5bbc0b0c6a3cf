#include "FrameCache.h"

#include <weft/MemoryBudget.h>

#include <algorithm>
#include <limits>

namespace weft::editor {

QString formatBytes(std::size_t bytes) {
    const double b = double(bytes);
    if (b >= double(1ull << 30)) return QString("%1 GiB").arg(b / double(1ull << 30), 0, 'f', 1);
    if (b >= double(1ull << 20)) return QString("%1 MiB").arg(b / double(1ull << 20), 0, 'f', 0);
    if (b >= 1024) return QString("%1 KiB").arg(b / 1024, 0, 'f', 1);
    return QString("%1 B").arg(bytes);
}

std::size_t largestCacheLimit() {
    const double half = availableMemoryBytes() / 2;
    return half >= double(std::numeric_limits<std::size_t>::max())
               ? std::numeric_limits<std::size_t>::max()
               : std::size_t(half);
}

void FrameCache::setLimit(std::size_t bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    limit_ = bytes;
    if (whenFull_ == WhenFull::DropOldest)
        while (frames_.size() > 1 && bytes_ > limit_) dropFrontLocked();
}

std::size_t FrameCache::limit() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return limit_;
}

void FrameCache::setWhenFull(WhenFull policy) {
    std::lock_guard<std::mutex> lock(mutex_);
    whenFull_ = policy;
    if (policy == WhenFull::DropOldest) stopped_ = false;
}

FrameCache::WhenFull FrameCache::whenFull() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return whenFull_;
}

void FrameCache::dropFrontLocked() {
    bytes_ -= frames_.front().bytes;
    frames_.pop_front();
    ++dropped_;
    ++revision_;
    if (frames_.empty()) return;
    // The new first frame now holds alone what it shared with the one dropped.
    CachedFrame& first = frames_.front();
    const std::size_t own = first.snapshot ? first.snapshot->bytes() : 0;
    bytes_ += own - first.bytes;
    first.bytes = own;
}

bool FrameCache::append(std::shared_ptr<const SimulationSnapshot> snapshot, const FrameStats& stats,
                        double stepsPerSecond) {
    std::lock_guard<std::mutex> lock(mutex_);
    const SimulationSnapshot* previous = frames_.empty() ? nullptr : frames_.back().snapshot.get();
    const std::size_t bytes = snapshot ? snapshot->bytesBeyond(previous) : 0;
    if (bytes_ + bytes > limit_ && !frames_.empty()) {
        if (whenFull_ == WhenFull::Stop) {
            stopped_ = true;
            return false;
        }
        while (!frames_.empty() && bytes_ + bytes > limit_) dropFrontLocked();
    }
    // Dropping the frame before it makes the new one hold its shared parts alone.
    const std::size_t own = frames_.empty() ? (snapshot ? snapshot->bytes() : 0) : bytes;
    frames_.push_back({std::move(snapshot), stats, stepsPerSecond, own});
    bytes_ += own;
    return true;
}

void FrameCache::replaceLast(std::shared_ptr<const SimulationSnapshot> snapshot,
                             const FrameStats& stats) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frames_.empty()) return;
    const SimulationSnapshot* previous =
        frames_.size() > 1 ? frames_[frames_.size() - 2].snapshot.get() : nullptr;
    CachedFrame& last = frames_.back();
    bytes_ -= last.bytes;
    last.bytes = snapshot ? snapshot->bytesBeyond(previous) : 0;
    bytes_ += last.bytes;
    last.snapshot = std::move(snapshot);
    last.stats = stats;
    ++revision_;
}

void FrameCache::truncateAfter(int index) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t keep = index < 0 ? 0 : std::size_t(index) + 1;
    if (keep < frames_.size()) {
        while (frames_.size() > keep) {
            bytes_ -= frames_.back().bytes;
            frames_.pop_back();
        }
        ++revision_;
    }
    stopped_ = false;
}

void FrameCache::clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.clear();
    bytes_ = 0;
    stopped_ = false;
    dropped_ = 0;
    ++revision_;
}

int FrameCache::size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return int(frames_.size());
}

std::optional<CachedFrame> FrameCache::at(int index) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index < 0 || std::size_t(index) >= frames_.size()) return std::nullopt;
    return frames_[std::size_t(index)];
}

std::optional<CachedFrame> FrameCache::last() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frames_.empty()) return std::nullopt;
    return frames_.back();
}

std::vector<CachedFrame> FrameCache::frames(int first) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (first < 0) first = 0;
    if (std::size_t(first) >= frames_.size()) return {};
    return std::vector<CachedFrame>(frames_.begin() + first, frames_.end());
}

int FrameCache::indexOfStep(std::int64_t step) const {
    std::lock_guard<std::mutex> lock(mutex_);
    // Frames are consecutive steps, but for an edit made between two of them nothing else.
    if (frames_.empty()) return -1;
    const std::int64_t offset = step - frames_.front().stats.step;
    if (offset >= 0 && std::size_t(offset) < frames_.size() &&
        frames_[std::size_t(offset)].stats.step == step)
        return int(offset);
    for (std::size_t f = 0; f < frames_.size(); ++f)
        if (frames_[f].stats.step == step) return int(f);
    return -1;
}

std::size_t FrameCache::bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return bytes_;
}

bool FrameCache::stopped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopped_;
}

int FrameCache::droppedFrames() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
}

std::uint64_t FrameCache::revision() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return revision_;
}

QString FrameCache::describe() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frames_.empty()) return QStringLiteral("cache empty");
    const double from = frames_.front().stats.time, to = frames_.back().stats.time;
    QString text = QString("cache %1 frames, %2–%3 s, %4 / %5")
                       .arg(frames_.size())
                       .arg(from, 0, 'f', 2)
                       .arg(to, 0, 'f', 2)
                       .arg(formatBytes(bytes_), formatBytes(limit_));
    if (stopped_)
        text += QString(", full: recording stopped at %1 s").arg(to, 0, 'f', 2);
    else if (dropped_ > 0)
        text += QString(", full: dropping the oldest (%1 dropped)").arg(dropped_);
    else
        text += whenFull_ == WhenFull::Stop ? QString(" (stops when full)")
                                            : QString(" (drops the oldest when full)");
    return text;
}

}  // namespace weft::editor
