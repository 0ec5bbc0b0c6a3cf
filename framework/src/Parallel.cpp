// parallelFor, parallelChunks and parallelPhases on a small persistent pool of std::threads.
//
// All three hand the pool a job: pieces numbered 0 .. total - 1 (parts or chunks), grouped into
// phases. Pieces are claimed in increasing order from one shared counter by whichever thread
// comes free; the caller takes piece 0 before it even publishes the job, so that a loop's first
// part stays in the caller's cache from one loop to the next. A piece of phase p + 1 waits, once
// claimed, until every piece of phase p has finished: the pieces are claimed in order, so all of
// phase p's are already running, and the sweep needs no other synchronisation. Who runs a piece
// never changes what it computes.
//
// A worker may come late, or not at all (its core busy elsewhere): the caller then runs what is
// left, and the job ends once every worker that joined it has left it. Joining is a handshake on
// two words: the worker writes the job into its `busy` line and then reads the job word again;
// the caller closes the job word and then reads every `busy` line. Both in sequential
// consistency, so at least one of them sees the other's write: either the caller waits for the
// worker, or the worker sees the job closed and does nothing. A worker therefore touches a job's
// counters and description only while the caller waits for it.
//
// Waiting threads spin for a short while, then sleep (C++20 atomic wait, a futex on Linux): a
// step makes several parallel loops a few microseconds apart, which spinning catches without a
// system call, while an idle pool never keeps a core busy for long. The spin has no PAUSE
// instruction: in a virtual machine a loop of them can make the hypervisor deschedule the
// virtual CPU (pause-loop exiting).

#include <weft/Parallel.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace weft {

namespace {

constexpr auto kSpinTime = std::chrono::microseconds(100);

// Returns once `value` differs from `old`: spins for up to kSpinTime, then sleeps.
std::uint32_t awaitChange(const std::atomic<std::uint32_t>& value, std::uint32_t old) {
    const auto until = std::chrono::steady_clock::now() + kSpinTime;
    for (unsigned n = 1;; ++n) {
        const std::uint32_t now = value.load(std::memory_order_acquire);
        if (now != old) return now;
        if (n % 64 == 0 && std::chrono::steady_clock::now() > until) break;
    }
    for (;;) {
        value.wait(old, std::memory_order_acquire);
        const std::uint32_t now = value.load(std::memory_order_acquire);
        if (now != old) return now;
    }
}

// Returns once `value` is at least `target` (it only grows while anyone waits on it).
void awaitAtLeast(const std::atomic<std::uint32_t>& value, std::uint32_t target) {
    for (std::uint32_t now = value.load(std::memory_order_acquire); now < target;)
        now = awaitChange(value, now);
}

// Set while a thread runs a piece, so that a parallel loop inside a body runs inline rather
// than waiting for a pool that is busy with its caller.
thread_local bool insidePiece = false;

constexpr std::size_t kNoPiece = std::numeric_limits<std::size_t>::max();

// The exception of the lowest piece that threw, among those one thread ran.
struct Failure {
    std::size_t piece = kNoPiece;
    std::exception_ptr error;

    void keep(const Failure& other) {
        if (other.piece < piece) *this = other;
    }
};

// What a job runs: pieces 0 .. phaseEnd.back() - 1, phase p ending before piece phaseEnd[p].
struct Job {
    std::span<const std::size_t> phaseEnd;
    void (*run)(const void* context, std::size_t phase, std::size_t piece) = nullptr;
    const void* context = nullptr;

    std::size_t total() const { return phaseEnd.empty() ? 0 : phaseEnd.back(); }
};

template <class Run>
Job makeJob(std::span<const std::size_t> phaseEnd, const Run& run) {
    return {phaseEnd,
            [](const void* context, std::size_t phase, std::size_t piece) {
                (*static_cast<const Run*>(context))(phase, piece);
            },
            &run};
}

// The pieces claimed and finished so far.
struct Counters {
    std::atomic<std::uint32_t> next{0};
    std::atomic<std::uint32_t> done{0};
};

// Runs `first` (a piece already claimed, or kNoPiece) and then claims pieces until none is left.
void work(const Job& job, Counters& counters, std::size_t first, Failure& failure) {
    const std::size_t total = job.total();
    std::size_t phase = 0;
    for (std::size_t piece = first;; piece = counters.next.fetch_add(1, std::memory_order_relaxed)) {
        if (piece == kNoPiece) continue;
        if (piece >= total) return;
        while (piece >= job.phaseEnd[phase]) ++phase;
        if (phase > 0) awaitAtLeast(counters.done, std::uint32_t(job.phaseEnd[phase - 1]));
        insidePiece = true;
        try {
            job.run(job.context, phase, piece);
        } catch (...) {
            failure.keep({piece, std::current_exception()});
        }
        insidePiece = false;
        // Release: the piece's writes happen before anyone sees it finished. The piece that
        // completes a phase wakes whoever sleeps waiting for it.
        const std::size_t finished = counters.done.fetch_add(1, std::memory_order_acq_rel) + 1;
        if (finished == job.phaseEnd[phase]) counters.done.notify_all();
    }
}

// The job word: a sequence number, whether the job is open, and how many workers may join it.
constexpr std::uint32_t kOpen = 0x100;
constexpr std::uint32_t kHelperMask = 0xff;
constexpr int kMostHelpers = 255;
constexpr std::uint32_t kSequenceMask = (1u << 23) - 1;

class ThreadPool {
public:
    ~ThreadPool() {
        stop_.store(true, std::memory_order_release);
        word_.fetch_add(1u << 9, std::memory_order_release);
        word_.notify_all();
        for (auto& worker : workers_) worker->thread.join();
    }

    // Runs every piece of the job with up to threads - 1 workers; false when the pool is busy
    // with another caller, in which case nothing ran.
    bool run(const Job& job, int threads) {
        std::unique_lock lock(submit_, std::try_to_lock);
        if (!lock.owns_lock()) return false;
        const std::size_t total = job.total();
        const int helpers = int(std::min<std::size_t>(
            {std::size_t(std::max(threads - 1, 0)), total - 1, std::size_t(kMostHelpers)}));
        while (int(workers_.size()) < helpers) addWorker();
        // The job's fields are written before its word opens: whoever reads the open word
        // sees them. Piece 0 is the caller's.
        job_ = &job;
        counters_.next.store(1, std::memory_order_relaxed);
        counters_.done.store(0, std::memory_order_relaxed);
        sequence_ = (sequence_ + 1) & kSequenceMask;
        const std::uint32_t open = (sequence_ << 9) | kOpen | std::uint32_t(helpers);
        word_.store(open, std::memory_order_seq_cst);
        word_.notify_all();

        Failure failure;
        work(job, counters_, 0, failure);

        word_.store(open & ~kOpen, std::memory_order_seq_cst);
        for (int k = 0; k < helpers; ++k) {
            Worker& worker = *workers_[std::size_t(k)];
            for (std::uint32_t busy = worker.busy.load(std::memory_order_seq_cst); busy == open;)
                busy = awaitChange(worker.busy, busy);
            failure.keep(worker.failure);
            worker.failure = {};
        }
        if (failure.error) std::rethrow_exception(failure.error);
        return true;
    }

private:
    struct alignas(64) Worker {
        std::atomic<std::uint32_t> busy{0};  // the job word it has joined, 0 when out of jobs
        Failure failure;                     // written while busy, read once it is out
        int index = 0;
        std::thread thread;
    };

    void addWorker() {
        auto worker = std::make_unique<Worker>();
        Worker* self = worker.get();
        self->index = int(workers_.size());
        // A new worker has seen every job so far.
        const std::uint32_t seen = word_.load(std::memory_order_relaxed);
        worker->thread = std::thread([this, self, seen] { workerLoop(*self, seen); });
        workers_.push_back(std::move(worker));
    }

    void workerLoop(Worker& worker, std::uint32_t last) {
        for (;;) {
            const std::uint32_t word = awaitChange(word_, last);
            last = word;
            if (stop_.load(std::memory_order_acquire)) return;
            if (!(word & kOpen) || worker.index >= int(word & kHelperMask)) continue;
            worker.busy.store(word, std::memory_order_seq_cst);
            if (word_.load(std::memory_order_seq_cst) == word)
                work(*job_, counters_, kNoPiece, worker.failure);
            // Release: the pieces' writes and the failure happen before the caller sees it out.
            worker.busy.store(0, std::memory_order_release);
            worker.busy.notify_one();
        }
    }

    std::mutex submit_;
    std::vector<std::unique_ptr<Worker>> workers_;
    std::uint32_t sequence_ = 0;
    // One line for what every job touches: its word, its description and its counters.
    alignas(64) std::atomic<std::uint32_t> word_{0};
    std::atomic<bool> stop_{false};
    const Job* job_ = nullptr;
    Counters counters_;
};

ThreadPool& pool() {
    static ThreadPool instance;
    return instance;
}

// Runs the job on the pool, or inline in piece order when there is one thread or one piece,
// inside another piece, or while another thread has the pool: the pieces are the same either
// way, so the results are too.
void runJob(const Job& job, int threads) {
    const std::size_t total = job.total();
    if (total == 0) return;
    if (total > std::numeric_limits<std::uint32_t>::max() - 1)
        throw std::length_error("weft: a parallel loop of more than 2^32 pieces");
    if (threads > 1 && total > 1 && !insidePiece && pool().run(job, threads)) return;
    const bool outer = !insidePiece;
    Counters counters;
    counters.next.store(1, std::memory_order_relaxed);
    Failure failure;
    work(job, counters, 0, failure);
    if (!outer) insidePiece = true;  // work() cleared it
    if (failure.error) std::rethrow_exception(failure.error);
}

std::size_t blockCount(std::size_t count, std::size_t grain) { return (count + grain - 1) / grain; }

}  // namespace

int partCount(int threads, std::size_t count, std::size_t grain) {
    grain = std::max<std::size_t>(grain, 1);
    if (count == 0) return 0;
    if (threads <= 1) return 1;
    return static_cast<int>(std::min<std::size_t>(std::size_t(threads), blockCount(count, grain)));
}

std::pair<std::size_t, std::size_t> partRange(std::size_t count, std::size_t grain, int parts,
                                              int part) {
    grain = std::max<std::size_t>(grain, 1);
    if (parts <= 0) return {0, 0};
    // Whole blocks of `grain` are shared out as evenly as integer division allows; only the
    // last block may be short, and it always belongs to the last part.
    const std::size_t blocks = blockCount(count, grain);
    const std::size_t first = blocks * std::size_t(part) / std::size_t(parts);
    const std::size_t last = blocks * std::size_t(part + 1) / std::size_t(parts);
    return {std::min(first * grain, count), std::min(last * grain, count)};
}

void parallelFor(int threads, std::size_t count, const RangeBody& body, std::size_t grain) {
    grain = std::max<std::size_t>(grain, 1);
    const int parts = partCount(threads, count, grain);
    const std::size_t phaseEnd[1] = {std::size_t(parts)};
    const auto run = [&](std::size_t, std::size_t part) {
        const auto [begin, end] = partRange(count, grain, parts, int(part));
        body(begin, end);
    };
    runJob(makeJob(phaseEnd, run), threads);
}

void parallelChunks(int threads, std::size_t count, std::size_t chunk, const RangeBody& body) {
    chunk = std::max<std::size_t>(chunk, 1);
    const std::size_t phaseEnd[1] = {chunkCount(count, chunk)};
    const auto run = [&](std::size_t, std::size_t piece) {
        body(piece * chunk, std::min(count, (piece + 1) * chunk));
    };
    runJob(makeJob(phaseEnd, run), threads);
}

void parallelPhases(int threads, std::span<const Phase> phases, const PhaseBody& body) {
    // Up to 16 phases without an allocation: a sweep runs every substep.
    std::size_t fixed[16];
    std::vector<std::size_t> grown;
    std::span<std::size_t> phaseEnd(fixed, phases.size());
    if (phases.size() > std::size(fixed)) {
        grown.resize(phases.size());
        phaseEnd = grown;
    }
    std::size_t total = 0;
    for (std::size_t p = 0; p < phases.size(); ++p) {
        total += chunkCount(phases[p].count, std::max<std::size_t>(phases[p].chunk, 1));
        phaseEnd[p] = total;
    }
    const auto run = [&](std::size_t phase, std::size_t piece) {
        const std::size_t chunk = std::max<std::size_t>(phases[phase].chunk, 1);
        const std::size_t first = (phase == 0 ? piece : piece - phaseEnd[phase - 1]) * chunk;
        body(phase, first, std::min(phases[phase].count, first + chunk));
    };
    runJob(makeJob(phaseEnd, run), threads);
}

int hardwareThreads() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace weft
