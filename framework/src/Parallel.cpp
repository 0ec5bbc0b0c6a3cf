// parallelFor, parallelChunks and parallelPhases on a small persistent pool of std::threads.
//
// All three hand the pool a job: one or more phases, each a number of pieces (parts or chunks),
// every piece of a phase finishing before any piece of the next starts. The threads of a job
// are its slots: slot 0 is the caller, slot k + 1 worker k. Each phase's pieces are shared out
// between the slots as contiguous ranges (partRange), the same ranges in every phase's turn;
// a thread takes the pieces of its own range from the front, one at a time, and once it has
// none left it takes pieces of the others' ranges from the back. A thread's range lives on its
// own cache line: while every thread has work of its own, claiming a piece touches no line
// that another thread uses, and a thread keeps its part of the cloth in its own cache from
// one loop to the next. Lines move between cores only where threads meet: at the end of a
// phase, when one takes over what another has left, and when they wait for each other.
//
// A thread may come late, or not at all (its core busy elsewhere): the others then take its
// pieces, so that a busy core costs its share of parallelism and nothing more. Who runs a
// piece never changes what it computes. A thread that has joined the job keeps its range to
// itself for a while (kPatience) after another has run out: taking its last pieces would move
// their data to the other core and back at the next phase, which costs more than the wait
// when the machine moves lines between its cores slowly; a thread that has not joined, or
// that is still behind after that while (its core taken away), has its pieces taken.
//
// At the end of each phase a thread adds the pieces it finished in it to the job's count of
// finished pieces, and waits until that count covers every piece of the phases so far; the
// thread whose addition completes a phase wakes any that sleep. A range for a later phase is
// set by whichever thread first reaches it after that wait (a compare and swap on the range's
// word: every earlier range is used up by then, so no other thread can still be claiming
// from it).
//
// A worker joins a job by a handshake on two words: it writes the job into its `busy` word and
// then reads the job word again; the caller, once it has nothing left to claim, closes the job
// word and then reads every `busy` word. Both in sequential consistency, so at least one of
// them sees the other's write: either the caller waits for the worker, or the worker sees the
// job closed and does nothing. A worker therefore touches a job only while the caller waits
// for it.
//
// Waiting threads spin for a short while, then sleep (C++20 atomic wait, a futex on Linux): a
// step makes several parallel loops a few microseconds apart, which spinning catches without
// a system call, while an idle pool never keeps a core busy for long, and a thread waiting for
// one that its core's scheduler has set aside lets the scheduler run that one in its place.
// The words they sleep on count their sleepers themselves (Signal): the standard library's
// notify makes a system call whenever any thread waits on any word that shares its slot in a
// small table of waiters, which made one at nearly every phase of a sweep.
// The spin has no PAUSE instruction: in a virtual machine a loop of them can make the
// hypervisor deschedule the virtual CPU (pause-loop exiting).

#include <weft/Parallel.h>

#include <algorithm>
#include <array>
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
// How long a thread out of pieces waits for the others to finish theirs before it takes them.
constexpr auto kPatience = std::chrono::microseconds(50);

// A word that threads may sleep on until it changes, and the count of those that do, side by
// side (in one cache line): whoever changes the word calls wake(), which costs a system call only
// when a thread sleeps (and the line is already its own, having just written the word).
struct Signal {
    std::atomic<std::uint32_t> value{0};
    mutable std::atomic<std::uint32_t> sleepers{0};

    void wake() {
        // Against sleep(): the change is seen before the count, or the count before the check.
        std::atomic_thread_fence(std::memory_order_seq_cst);
        if (sleepers.load(std::memory_order_relaxed) != 0) value.notify_all();
    }
    void sleep(std::uint32_t old) const {
        sleepers.fetch_add(1, std::memory_order_relaxed);
        std::atomic_thread_fence(std::memory_order_seq_cst);
        if (value.load(std::memory_order_relaxed) == old)
            value.wait(old, std::memory_order_relaxed);
        sleepers.fetch_sub(1, std::memory_order_relaxed);
    }
};

// Returns once the signal's value differs from `old`: spins for up to kSpinTime, then sleeps.
std::uint32_t awaitChange(const Signal& signal, std::uint32_t old) {
    const auto until = std::chrono::steady_clock::now() + kSpinTime;
    for (unsigned n = 1;; ++n) {
        const std::uint32_t now = signal.value.load(std::memory_order_acquire);
        if (now != old) return now;
        if (n % 64 == 0 && std::chrono::steady_clock::now() > until) break;
    }
    for (;;) {
        signal.sleep(old);
        const std::uint32_t now = signal.value.load(std::memory_order_acquire);
        if (now != old) return now;
    }
}

// Returns once the signal's value is at least `target` (it only grows while anyone waits).
void awaitAtLeast(const Signal& signal, std::uint32_t target) {
    for (std::uint32_t now = signal.value.load(std::memory_order_acquire); now < target;)
        now = awaitChange(signal, now);
}

// Set while a thread runs a piece, so that a parallel loop inside a body runs inline rather
// than waiting for a pool that is busy with its caller.
thread_local bool insidePiece = false;

// A piece: its phase and its index in the phase.
struct PieceId {
    std::size_t phase = std::numeric_limits<std::size_t>::max();
    std::size_t piece = 0;

    bool operator<(const PieceId& other) const {
        return phase != other.phase ? phase < other.phase : piece < other.piece;
    }
};

// The exception of the lowest piece that threw, among those one thread ran.
struct Failure {
    PieceId at;
    std::exception_ptr error;

    void keep(const Failure& other) {
        if (other.error && (!error || other.at < at)) *this = other;
    }
};

// What a job runs: phases firstPhase, firstPhase + 1, ..., phase firstPhase + p having
// pieces[p] pieces; run(context, phase, piece) runs one.
struct Job {
    std::span<const std::size_t> pieces;
    std::size_t firstPhase = 0;
    void (*run)(const void* context, std::size_t phase, std::size_t piece) = nullptr;
    const void* context = nullptr;

    // Runs a piece of phase p of this job, keeping what it throws.
    void runPiece(std::size_t p, std::size_t piece, Failure& failure) const {
        const bool outer = !insidePiece;
        insidePiece = true;
        try {
            run(context, firstPhase + p, piece);
        } catch (...) {
            failure.keep({{firstPhase + p, piece}, std::current_exception()});
        }
        if (outer) insidePiece = false;
    }
};

// A slot's unclaimed pieces [front, back) of one phase of the job, packed in one word.
struct Range {
    std::uint64_t phase = 0, front = 0, back = 0;
};
constexpr int kIndexBits = 28;
constexpr std::uint64_t kIndexMask = (std::uint64_t(1) << kIndexBits) - 1;
constexpr std::size_t kMostPiecesPerPhase = kIndexMask;
constexpr std::size_t kMostPhasesPerJob = 255;
constexpr std::uint64_t kMostPiecesPerJob = std::numeric_limits<std::uint32_t>::max();
constexpr int kMostSlots = 256;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

constexpr std::uint64_t pack(Range r) {
    return (r.phase << (2 * kIndexBits)) | (r.front << kIndexBits) | r.back;
}
constexpr Range unpack(std::uint64_t word) {
    return {word >> (2 * kIndexBits), (word >> kIndexBits) & kIndexMask, word & kIndexMask};
}

// The job word: a sequence number, whether the job is open, and its number of slots - 1.
constexpr std::uint32_t kOpen = 0x100;
constexpr std::uint32_t kHelperMask = 0xff;
constexpr std::uint32_t kSequenceMask = (1u << 23) - 1;

class ThreadPool {
public:
    ThreadPool() { slots_[0] = std::make_unique<Slot>(); }

    ~ThreadPool() {
        stop_.store(true, std::memory_order_release);
        word_.value.fetch_add(1u << 9, std::memory_order_release);
        word_.wake();
        for (auto& worker : workers_) worker->thread.join();
    }

    // Runs every piece of the job on up to `slots` threads; false when the pool is busy with
    // another caller, in which case nothing ran.
    bool run(const Job& job, int slots) {
        std::unique_lock lock(submit_, std::try_to_lock);
        if (!lock.owns_lock()) return false;
        while (int(workers_.size()) < slots - 1) addWorker();
        // Everything a worker reads is written before the job word opens. The caller's first
        // piece is its own before any worker can look.
        std::size_t first = kNone;
        for (int s = 0; s < slots; ++s) {
            Slot& slot = *slots_[std::size_t(s)];
            auto [front, back] = partRange(job.pieces[0], 1, slots, s);
            if (s == 0 && front < back) first = front++;
            slot.range.store(pack({0, front, back}), std::memory_order_relaxed);
        }
        finished_.value.store(0, std::memory_order_relaxed);
        job_ = &job;
        sequence_ = (sequence_ + 1) & kSequenceMask;
        const std::uint32_t open = (sequence_ << 9) | kOpen | std::uint32_t(slots - 1);
        word_.value.store(open, std::memory_order_release);
        word_.wake();

        Failure failure;
        work(job, open, 0, slots, failure, first);

        word_.value.store(open & ~kOpen, std::memory_order_seq_cst);
        for (int s = 1; s < slots; ++s) {
            Slot& slot = *slots_[std::size_t(s)];
            for (std::uint32_t busy = slot.busy.value.load(std::memory_order_seq_cst);
                 busy == open;)
                busy = awaitChange(slot.busy, busy);
            failure.keep(slot.failure);
            slot.failure = {};
        }
        if (failure.error) std::rethrow_exception(failure.error);
        return true;
    }

private:
    // What a thread of a job shares with the others, on a line of its own.
    struct alignas(64) Slot {
        std::atomic<std::uint64_t> range{0};  // its unclaimed pieces
        Signal busy;                          // a worker's: the job word it joined, or 0
        Failure failure;                      // a worker's: written while busy
    };
    struct Worker {
        int slot = 0;
        std::thread thread;
    };

    void addWorker() {
        auto worker = std::make_unique<Worker>();
        worker->slot = int(workers_.size()) + 1;
        slots_[std::size_t(worker->slot)] = std::make_unique<Slot>();
        // A new worker has seen every job so far.
        const std::uint32_t seen = word_.value.load(std::memory_order_relaxed);
        worker->thread = std::thread([this, slot = worker->slot, seen] { workerLoop(slot, seen); });
        workers_.push_back(std::move(worker));
    }

    void workerLoop(int me, std::uint32_t last) {
        Slot& slot = *slots_[std::size_t(me)];
        for (;;) {
            const std::uint32_t word = awaitChange(word_, last);
            last = word;
            if (stop_.load(std::memory_order_acquire)) return;
            const int slots = int(word & kHelperMask) + 1;
            if (!(word & kOpen) || me >= slots) continue;
            slot.busy.value.store(word, std::memory_order_seq_cst);
            if (word_.value.load(std::memory_order_seq_cst) == word)
                work(*job_, word, me, slots, slot.failure, kNone);
            // Release: the pieces' writes and the failure happen before the caller sees it out.
            slot.busy.value.store(0, std::memory_order_release);
            slot.busy.wake();
        }
    }

    // Runs pieces of every phase of the job (whose job word is `open`), as slot `me` of
    // `slots`, until none is left, starting with piece `first` of phase 0 when it is one
    // already claimed.
    void work(const Job& job, std::uint32_t open, int me, int slots, Failure& failure,
              std::size_t first) {
        std::uint32_t before = 0;  // pieces of the phases before this one
        for (std::size_t p = 0; p < job.pieces.size(); ++p) {
            if (p > 0) awaitAtLeast(finished_, before);
            const std::uint32_t end = before + std::uint32_t(job.pieces[p]);
            std::size_t piece = first;
            first = kNone;
            bool patient = true;
            for (;;) {
                std::uint32_t finished = 0;  // by this thread, since it last counted
                while (piece != kNone || claim(job, p, open, me, slots, patient, piece)) {
                    job.runPiece(p, piece, failure);
                    ++finished;
                    piece = kNone;
                }
                // Release: the pieces' writes happen before anyone counts them finished.
                if (finished > 0 &&
                    finished_.value.fetch_add(finished, std::memory_order_acq_rel) + finished ==
                        end)
                    finished_.wake();
                if (!patient || !awaitOthers(end)) break;
                patient = false;  // still behind: their pieces are taken from now on
            }
            before = end;
        }
    }

    // Spins for up to kPatience while the phase ending at `end` pieces is unfinished; true
    // when it is still unfinished then.
    bool awaitOthers(std::uint32_t end) const {
        const auto until = std::chrono::steady_clock::now() + kPatience;
        for (unsigned n = 1;; ++n) {
            if (finished_.value.load(std::memory_order_acquire) >= end) return false;
            if (n % 64 == 0 && std::chrono::steady_clock::now() > until) return true;
        }
    }

    // A piece of phase p: the front of slot me's range, or else the back of another's
    // (while `patient`, only of a slot whose thread has not joined the job).
    bool claim(const Job& job, std::size_t p, std::uint32_t open, int me, int slots,
               bool patient, std::size_t& piece) {
        if (take(job, p, me, slots, true, piece)) return true;
        for (int k = 1; k < slots; ++k) {
            const int other = (me + k) % slots;
            if (patient && joined(other, open)) continue;
            if (take(job, p, other, slots, false, piece)) return true;
        }
        return false;
    }

    // Whether slot s's thread works on the job whose word is `open` (the caller always does).
    bool joined(int s, std::uint32_t open) const {
        return s == 0 || slots_[std::size_t(s)]->busy.value.load(std::memory_order_acquire) == open;
    }

    bool take(const Job& job, std::size_t p, int s, int slots, bool front, std::size_t& piece) {
        std::atomic<std::uint64_t>& word = slots_[std::size_t(s)]->range;
        std::uint64_t seen = word.load(std::memory_order_acquire);
        for (;;) {
            const Range r = unpack(seen);
            if (r.phase > p) return false;  // phase p is over
            if (r.phase < p) {
                // The range of an earlier phase, used up: this thread is the first here.
                const auto [first, last] = partRange(job.pieces[p], 1, slots, s);
                const std::uint64_t fresh = pack({p, first, last});
                if (word.compare_exchange_weak(seen, fresh, std::memory_order_acq_rel,
                                               std::memory_order_acquire))
                    seen = fresh;
                continue;
            }
            if (r.front >= r.back) return false;
            const Range rest =
                front ? Range{p, r.front + 1, r.back} : Range{p, r.front, r.back - 1};
            if (word.compare_exchange_weak(seen, pack(rest), std::memory_order_acq_rel,
                                           std::memory_order_acquire)) {
                piece = front ? r.front : r.back - 1;
                return true;
            }
        }
    }

    std::mutex submit_;
    std::vector<std::unique_ptr<Worker>> workers_;
    // Slot 0 is the caller's. A fixed array, not a vector: a worker reads its own slot's
    // pointer as it starts, while the caller may be adding the next worker and its slot.
    std::array<std::unique_ptr<Slot>, kMostSlots> slots_;
    std::uint32_t sequence_ = 0;
    // One line for what starts a job: its word and its description.
    alignas(64) Signal word_;
    std::atomic<bool> stop_{false};
    const Job* job_ = nullptr;
    // Pieces of the job finished, as counted at the ends of phases.
    alignas(64) Signal finished_;
};

ThreadPool& pool() {
    static ThreadPool instance;
    return instance;
}

// Runs the job on the pool, or inline in order when there is one thread, inside another piece,
// or while another thread has the pool: the pieces are the same either way, so the results are
// too. A job of more phases than a range's word can name runs as several.
void runJob(const Job& job, int threads) {
    std::size_t most = 0;
    for (std::size_t count : job.pieces) {
        if (count > kMostPiecesPerPhase)
            throw std::length_error("weft: a parallel loop of more than 2^28 pieces");
        most = std::max(most, count);
    }
    if (most == 0) return;
    // A job of more phases or pieces than its counters can name runs as several, in order.
    std::uint64_t pieces = 0;
    std::size_t fit = 0;
    while (fit < job.pieces.size() && fit < kMostPhasesPerJob &&
           pieces + job.pieces[fit] <= kMostPiecesPerJob)
        pieces += job.pieces[fit++];
    if (fit < job.pieces.size()) {
        Job part = job;
        part.pieces = job.pieces.first(fit);
        runJob(part, threads);
        part.pieces = job.pieces.subspan(fit);
        part.firstPhase = job.firstPhase + fit;
        runJob(part, threads);
        return;
    }
    const int slots = int(std::min<std::size_t>({std::size_t(std::max(threads, 1)), most,
                                                 std::size_t(kMostSlots)}));
    if (slots > 1 && !insidePiece && pool().run(job, slots)) return;
    Failure failure;
    for (std::size_t p = 0; p < job.pieces.size(); ++p)
        for (std::size_t piece = 0; piece < job.pieces[p]; ++piece) job.runPiece(p, piece, failure);
    if (failure.error) std::rethrow_exception(failure.error);
}

template <class Run>
void runJob(std::span<const std::size_t> pieces, const Run& run, int threads) {
    const Job job{pieces, 0,
                  [](const void* context, std::size_t phase, std::size_t piece) {
                      (*static_cast<const Run*>(context))(phase, piece);
                  },
                  &run};
    runJob(job, threads);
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
    const std::size_t pieces[1] = {std::size_t(parts)};
    runJob(
        pieces,
        [&](std::size_t, std::size_t part) {
            const auto [begin, end] = partRange(count, grain, parts, int(part));
            body(begin, end);
        },
        threads);
}

void parallelChunks(int threads, std::size_t count, std::size_t chunk, const RangeBody& body) {
    chunk = std::max<std::size_t>(chunk, 1);
    const std::size_t pieces[1] = {chunkCount(count, chunk)};
    runJob(
        pieces,
        [&](std::size_t, std::size_t piece) {
            body(piece * chunk, std::min(count, (piece + 1) * chunk));
        },
        threads);
}

void parallelPhases(int threads, std::span<const Phase> phases, const PhaseBody& body) {
    // Up to 16 phases without an allocation: a sweep runs every substep.
    std::size_t fixed[16];
    std::vector<std::size_t> grown;
    std::span<std::size_t> pieces(fixed, std::min(phases.size(), std::size(fixed)));
    if (phases.size() > std::size(fixed)) {
        grown.resize(phases.size());
        pieces = grown;
    }
    for (std::size_t p = 0; p < phases.size(); ++p)
        pieces[p] = chunkCount(phases[p].count, std::max<std::size_t>(phases[p].chunk, 1));
    runJob(
        std::span<const std::size_t>(pieces),
        [&](std::size_t phase, std::size_t piece) {
            const std::size_t chunk = std::max<std::size_t>(phases[phase].chunk, 1);
            body(phase, piece * chunk, std::min(phases[phase].count, (piece + 1) * chunk));
        },
        threads);
}

int hardwareThreads() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace weft
