// parallelFor on a small persistent pool of std::threads.
//
// Part 0 belongs to the calling thread and part k + 1 to worker k. Each worker has a mailbox,
// one cache line holding its part of the job and a slot that says which job it is and
// whether someone has taken it, and a line of its own on which the part is reported done:
// handing a part over and back moves two cache lines. A part runs exactly once, by its
// worker or, when that worker has not taken it by the time the caller finished its own part,
// by the caller: a worker whose core is busy elsewhere (a loaded machine, a virtual CPU the
// hypervisor holds back) then costs nothing but its share of parallelism. Who runs a part
// never changes what it computes.
//
// Waiting threads spin for a short while, then sleep (C++20 atomic wait, a futex on Linux):
// a step makes several parallel loops a few microseconds apart, which spinning catches
// without a system call, while an idle pool never keeps a core busy for long. The spin has
// no PAUSE instruction: in a virtual machine a loop of them can make the hypervisor
// deschedule the virtual CPU (pause-loop exiting).

#include <weft/Parallel.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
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

// Set while a thread runs a part, so that a parallelFor inside a body runs inline rather
// than waiting for a pool that is busy with its caller.
thread_local bool insidePart = false;

// Runs one part, keeping what it throws.
void runPart(const RangeBody& body, std::size_t begin, std::size_t end, std::exception_ptr& error) {
    insidePart = true;
    try {
        body(begin, end);
    } catch (...) {
        error = std::current_exception();
    }
    insidePart = false;
}

// A mailbox slot: the job number shifted left, and the low bit set once the job is taken.
constexpr std::uint32_t kTaken = 1;
constexpr std::uint32_t kJobMask = 0x7fffffffu;
constexpr std::uint32_t openSlot(std::uint32_t job) { return job << 1; }

class ThreadPool {
public:
    ~ThreadPool() {
        for (auto& worker : workers_) {
            worker->mail.stop.store(true, std::memory_order_release);
            worker->mail.slot.fetch_add(2, std::memory_order_release);
            worker->mail.slot.notify_one();
        }
        for (auto& worker : workers_) worker->thread.join();
    }

    // Runs parts [0, parts) of the job; false when the pool is busy with another caller, in
    // which case nothing ran.
    bool run(const RangeBody& body, std::size_t count, std::size_t grain, int parts) {
        std::unique_lock lock(submit_, std::try_to_lock);
        if (!lock.owns_lock()) return false;
        while (int(workers_.size()) < parts - 1) addWorker();
        job_ = (job_ + 1) & kJobMask;
        // The mailbox's fields are written before its slot opens: whoever takes the job from
        // the slot sees the part.
        for (int k = 0; k + 1 < parts; ++k) {
            Mailbox& mail = workers_[std::size_t(k)]->mail;
            const auto [begin, end] = partRange(count, grain, parts, k + 1);
            mail.body = &body;
            mail.begin = begin;
            mail.end = end;
            mail.slot.store(openSlot(job_), std::memory_order_release);
            mail.slot.notify_one();
        }
        std::exception_ptr error;
        const auto [begin, end] = partRange(count, grain, parts, 0);
        runPart(body, begin, end, error);
        for (int k = 0; k + 1 < parts; ++k) {
            Worker& worker = *workers_[std::size_t(k)];
            // Usually the worker is done already: one look at its report line then suffices,
            // without touching the mailbox line the worker last wrote.
            std::uint32_t open = openSlot(job_);
            if (worker.report.done.load(std::memory_order_acquire) != job_ &&
                worker.mail.slot.load(std::memory_order_relaxed) == open &&
                worker.mail.slot.compare_exchange_strong(open, open | kTaken,
                                                         std::memory_order_acq_rel)) {
                // Not taken yet: its worker is not running, so the part runs here.
                std::exception_ptr stolen;
                runPart(body, worker.mail.begin, worker.mail.end, stolen);
                if (!error && stolen) error = stolen;
                continue;
            }
            for (std::uint32_t done = worker.report.done.load(std::memory_order_acquire);
                 done != job_;)
                done = awaitChange(worker.report.done, done);
            // The lowest part's exception, whichever thread finished first.
            if (!error && worker.report.error) error = worker.report.error;
            worker.report.error = nullptr;
        }
        if (error) std::rethrow_exception(error);
        return true;
    }

private:
    struct alignas(64) Mailbox {
        std::atomic<std::uint32_t> slot{0};
        std::atomic<bool> stop{false};
        const RangeBody* body = nullptr;
        std::size_t begin = 0, end = 0;
    };
    struct alignas(64) Report {
        std::atomic<std::uint32_t> done{0};
        std::exception_ptr error;
    };
    struct Worker {
        Mailbox mail;
        Report report;
        std::thread thread;
    };

    void addWorker() {
        auto worker = std::make_unique<Worker>();
        Worker* self = worker.get();
        // A new worker has seen every job so far: its slot starts closed at the current job.
        const std::uint32_t closed = openSlot(job_) | kTaken;
        worker->mail.slot.store(closed, std::memory_order_relaxed);
        worker->report.done.store(job_, std::memory_order_relaxed);
        worker->thread = std::thread([self, closed] { workerLoop(*self, closed); });
        workers_.push_back(std::move(worker));
    }

    static void workerLoop(Worker& worker, std::uint32_t last) {
        for (;;) {
            std::uint32_t slot = awaitChange(worker.mail.slot, last);
            last = slot;
            if (worker.mail.stop.load(std::memory_order_acquire)) return;
            if (slot & kTaken) continue;  // the caller ran it
            // Take exactly the job read, or none: a newer one has its own open slot.
            if (!worker.mail.slot.compare_exchange_strong(slot, slot | kTaken,
                                                          std::memory_order_acq_rel)) {
                last = slot;
                continue;
            }
            last = slot | kTaken;
            runPart(*worker.mail.body, worker.mail.begin, worker.mail.end, worker.report.error);
            // Release: the part's writes happen before the caller sees it done.
            worker.report.done.store(slot >> 1, std::memory_order_release);
            worker.report.done.notify_one();
        }
    }

    std::mutex submit_;
    std::vector<std::unique_ptr<Worker>> workers_;
    // Jobs are numbered modulo 2^31 (kJobMask): a slot holds the number shifted left by one.
    std::uint32_t job_ = 0;
};

ThreadPool& pool() {
    static ThreadPool instance;
    return instance;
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
    if (parts == 0) return;
    // Inline when there is one part, inside another part, or while another thread has the
    // pool: the parts are the same either way, so the results are too.
    if (parts == 1 || insidePart || !pool().run(body, count, grain, parts)) {
        for (int part = 0; part < parts; ++part) {
            const auto [begin, end] = partRange(count, grain, parts, part);
            body(begin, end);
        }
    }
}

int hardwareThreads() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace weft
