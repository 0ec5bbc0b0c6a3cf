// parallelFor: every index runs exactly once, in parts whose boundaries follow the documented
// rule (whole blocks of `grain`, shared out by integer division), on more than one thread
// when asked, with exceptions carried back to the caller, nested and concurrent calls safe.
// (Which thread runs a part varies; what a part covers does not.)
// parallelChunks and parallelPhases: the chunks follow their rule whatever the thread count,
// each phase finishes before the next starts, a thread held up in a piece leaves the other
// pieces to the others, and results written per chunk are the same bits under any
// interleaving of the threads.

#include <weft/Parallel.h>

#include <QtTest>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace weft;

namespace {

// Sleeps for a few microseconds now and then, so that the threads interleave differently
// from one run to the next.
void jitter(std::size_t seed) {
    thread_local std::minstd_rand random(unsigned(seed) + 1);
    if (random() % 4 == 0) std::this_thread::sleep_for(std::chrono::microseconds(random() % 50));
}

}  // namespace

class TestParallel : public QObject {
    Q_OBJECT
private slots:
    // Each index is written by the one part that holds it, so plain ints count the visits.
    void everyIndexRunsOnce() {
        for (std::size_t count : {0u, 1u, 5u, 1000u, 4097u}) {
            for (std::size_t grain : {1u, 7u, 256u}) {
                for (int threads : {1, 2, 3, 8}) {
                    std::vector<int> visits(count, 0);
                    std::mutex mutex;
                    std::vector<std::pair<std::size_t, std::size_t>> parts;
                    parallelFor(
                        threads, count,
                        [&](std::size_t begin, std::size_t end) {
                            for (std::size_t k = begin; k < end; ++k) ++visits[k];
                            std::lock_guard lock(mutex);
                            parts.emplace_back(begin, end);
                        },
                        grain);
                    const QString what = QString("count %1, grain %2, threads %3")
                                             .arg(count)
                                             .arg(grain)
                                             .arg(threads);
                    QVERIFY2(std::all_of(visits.begin(), visits.end(),
                                         [](int v) { return v == 1; }),
                             qPrintable(what));
                    QCOMPARE(int(parts.size()), partCount(threads, count, grain));
                    for (const auto& [begin, end] : parts) {
                        QVERIFY2(begin % grain == 0, qPrintable(what));
                        QVERIFY2(end % grain == 0 || end == count, qPrintable(what));
                        QVERIFY2(end - begin >= grain || end == count, qPrintable(what));
                    }
                }
            }
        }
    }

    // By hand. count 10, grain 4: blocks [0,4) [4,8) [8,10). Two parts: block 3 * 0 / 2 = 0 to
    // 3 * 1 / 2 = 1, then 1 to 3, so [0, 4) and [4, 10). Three parts: one block each.
    void partsFollowTheRule() {
        QCOMPARE(partRange(10, 4, 2, 0), std::make_pair(std::size_t(0), std::size_t(4)));
        QCOMPARE(partRange(10, 4, 2, 1), std::make_pair(std::size_t(4), std::size_t(10)));
        QCOMPARE(partRange(10, 4, 3, 0), std::make_pair(std::size_t(0), std::size_t(4)));
        QCOMPARE(partRange(10, 4, 3, 1), std::make_pair(std::size_t(4), std::size_t(8)));
        QCOMPARE(partRange(10, 4, 3, 2), std::make_pair(std::size_t(8), std::size_t(10)));
        // No more parts than blocks, one part without threads, none without work.
        QCOMPARE(partCount(2, 100, 64), 2);
        QCOMPARE(partCount(4, 100, 64), 2);
        QCOMPARE(partCount(2, 64, 64), 1);
        QCOMPARE(partCount(1, 1000, 1), 1);
        QCOMPARE(partCount(0, 1000, 1), 1);
        QCOMPARE(partCount(8, 0, 1), 0);
    }

    void chunksFollowTheirRule() {
        for (std::size_t count : {0u, 1u, 5u, 1000u, 4097u}) {
            for (std::size_t chunk : {1u, 7u, 256u}) {
                for (int threads : {1, 2, 3, 8}) {
                    std::vector<int> visits(count, 0);
                    std::vector<std::atomic<int>> chunks(chunkCount(count, chunk));
                    bool boundariesRight = true;
                    parallelChunks(threads, count, chunk, [&](std::size_t begin, std::size_t end) {
                        for (std::size_t k = begin; k < end; ++k) ++visits[k];
                        if (begin % chunk != 0 || end != std::min(count, begin + chunk))
                            boundariesRight = false;  // written only on failure, then read
                        ++chunks[chunkIndex(begin, chunk)];
                    });
                    const QString what = QString("count %1, chunk %2, threads %3")
                                             .arg(count)
                                             .arg(chunk)
                                             .arg(threads);
                    QVERIFY2(std::all_of(visits.begin(), visits.end(),
                                         [](int v) { return v == 1; }),
                             qPrintable(what));
                    QVERIFY2(boundariesRight, qPrintable(what));
                    for (const auto& c : chunks) QCOMPARE(c.load(), 1);
                }
            }
        }
        QCOMPARE(chunkCount(10, 4), std::size_t(3));
        QCOMPARE(chunkIndex(8, 4), std::size_t(2));
    }

    // Every piece of a phase has finished when any piece of the next starts, empty phases
    // included; more phases than one job holds (255) run as several, in order.
    void phasesRunInOrder() {
        for (int threads : {1, 2, 3, 4}) {
            for (std::size_t phaseCount : {1u, 5u, 300u}) {
                std::vector<Phase> phases;
                for (std::size_t p = 0; p < phaseCount; ++p)
                    phases.push_back({p % 3 == 1 ? 0 : 1 + 37 * (p % 4), 1 + p % 5});
                std::vector<std::atomic<std::size_t>> finished(phaseCount);
                std::atomic<bool> inOrder{true};
                std::vector<int> visits;
                std::vector<std::size_t> offset(phaseCount + 1, 0);
                for (std::size_t p = 0; p < phaseCount; ++p)
                    offset[p + 1] = offset[p] + phases[p].count;
                visits.assign(offset.back(), 0);
                parallelPhases(threads, phases,
                               [&](std::size_t p, std::size_t begin, std::size_t end) {
                                   if (p > 0 && finished[p - 1].load() != phases[p - 1].count)
                                       inOrder = false;
                                   jitter(begin);
                                   for (std::size_t k = begin; k < end; ++k)
                                       ++visits[offset[p] + k];
                                   finished[p] += end - begin;
                               });
                const QString what = QString("threads %1, phases %2").arg(threads).arg(phaseCount);
                QVERIFY2(inOrder, qPrintable(what));
                QVERIFY2(std::all_of(visits.begin(), visits.end(), [](int v) { return v == 1; }),
                         qPrintable(what));
            }
        }
    }

    // A thread held up in one piece does not hold up the others: while a worker's first piece
    // waits (up to 10 s), the caller runs every other piece, those of the worker's own range
    // included.
    void aHeldThreadLeavesTheRestToTheOthers() {
        constexpr std::size_t kPieces = 64;
        for (int round = 0; round < 3; ++round) {
            const std::thread::id caller = std::this_thread::get_id();
            std::atomic<std::size_t> byCaller{0};
            std::atomic<bool> held{false};
            parallelChunks(2, kPieces, 1, [&](std::size_t, std::size_t) {
                if (std::this_thread::get_id() == caller) {
                    ++byCaller;
                    return;
                }
                if (held.exchange(true)) return;
                const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
                while (byCaller.load() < kPieces - 1 && std::chrono::steady_clock::now() < until)
                    std::this_thread::yield();
            });
            // The caller ran all but the one the worker held (or all, if no worker came).
            QVERIFY(byCaller.load() >= kPieces - 1);
        }
    }

    // A sweep with per-chunk results, each phase reading the last one's: the same bits on 1 to
    // 4 threads, whatever the timing of each run.
    void resultsDoNotDependOnInterleaving() {
        constexpr std::size_t kCount = 5000, kChunk = 64, kPhases = 6;
        const auto sweep = [&](int threads) {
            // Each phase reads the values the last one wrote, anywhere in the range (perhaps
            // on another thread), and writes the other buffer.
            std::vector<float> values[2] = {std::vector<float>(kCount), std::vector<float>(kCount)};
            for (std::size_t k = 0; k < kCount; ++k) values[0][k] = 1.0f + float(k % 97) * 1e-3f;
            std::vector<float> sums(chunkCount(kCount, kChunk) * kPhases, 0.0f);
            std::vector<Phase> phases(kPhases, Phase{kCount, kChunk});
            parallelPhases(threads, phases, [&](std::size_t p, std::size_t begin, std::size_t end) {
                jitter(begin + p);
                const std::vector<float>& in = values[p % 2];
                std::vector<float>& out = values[(p + 1) % 2];
                float sum = 0;
                for (std::size_t k = begin; k < end; ++k) {
                    out[k] = in[k] * 0.999f + 1e-4f * in[(k + 1000) % kCount];
                    sum += out[k];
                }
                sums[p * chunkCount(kCount, kChunk) + chunkIndex(begin, kChunk)] = sum;
            });
            return sums;
        };
        const std::vector<float> one = sweep(1);
        for (int threads : {2, 3, 4})
            for (int run = 0; run < 5; ++run) {
                const std::vector<float> other = sweep(threads);
                QVERIFY2(std::memcmp(one.data(), other.data(), one.size() * sizeof(float)) == 0,
                         qPrintable(QString("threads %1, run %2").arg(threads).arg(run)));
            }
    }

    // The lowest piece's exception reaches the caller, from a chunk or a phase, after every
    // piece has run.
    void lowestPieceThrows() {
        for (int threads : {1, 2, 3}) {
            std::atomic<int> ran{0};
            try {
                parallelChunks(threads, 100, 10, [&](std::size_t begin, std::size_t) {
                    ++ran;
                    jitter(begin);
                    if (begin >= 30) throw std::runtime_error(std::to_string(begin));
                });
                QFAIL("no exception");
            } catch (const std::runtime_error& error) {
                QCOMPARE(QString(error.what()), QString("30"));
            }
            QCOMPARE(ran.load(), 10);
            const Phase phases[] = {{4, 1}, {4, 1}};
            try {
                parallelPhases(threads, phases, [&](std::size_t p, std::size_t begin, std::size_t) {
                    if (p == 1 || begin == 3)
                        throw std::runtime_error(std::to_string(p * 10 + begin));
                });
                QFAIL("no exception");
            } catch (const std::runtime_error& error) {
                QCOMPARE(QString(error.what()), QString("3"));
            }
        }
    }

    // Two parts run on two different threads, the caller's being one of them. Part 0 waits
    // (up to 10 s) for part 1 to start, so that the caller cannot take part 1 itself, as it
    // does when a worker is slow to start.
    void usesASecondThread() {
        for (int round = 0; round < 5; ++round) {
            std::atomic<bool> secondStarted{false};
            std::thread::id ids[2];
            parallelFor(2, 2, [&](std::size_t begin, std::size_t) {
                ids[begin] = std::this_thread::get_id();
                if (begin == 1) {
                    secondStarted = true;
                    return;
                }
                const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
                while (!secondStarted && std::chrono::steady_clock::now() < until)
                    std::this_thread::yield();
            });
            QVERIFY(secondStarted);
            QCOMPARE(ids[0], std::this_thread::get_id());
            QVERIFY(ids[1] != ids[0]);
        }
        QVERIFY(hardwareThreads() >= 1);
    }

    // An exception in a worker's part reaches the caller once every part has finished, and
    // the pool works afterwards.
    void exceptionsReachTheCaller() {
        std::atomic<int> finished{0};
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 parallelFor(2, 2, [&](std::size_t begin, std::size_t) {
                                     if (begin == 1) throw std::runtime_error("part 1 failed");
                                     ++finished;
                                 }));
        QCOMPARE(finished.load(), 1);
        std::vector<int> visits(100, 0);
        parallelFor(2, visits.size(), [&](std::size_t b, std::size_t e) {
            for (std::size_t k = b; k < e; ++k) ++visits[k];
        });
        QCOMPARE(std::count(visits.begin(), visits.end(), 1), 100L);
    }

    // A body that calls parallelFor itself: the inner loops run inline, nothing waits on a
    // pool that is busy with the outer loop.
    void nestedCallsComplete() {
        std::vector<int> visits(64 * 64, 0);
        parallelFor(2, 64, [&](std::size_t rowBegin, std::size_t rowEnd) {
            for (std::size_t row = rowBegin; row < rowEnd; ++row)
                parallelFor(2, 64, [&](std::size_t b, std::size_t e) {
                    for (std::size_t col = b; col < e; ++col) ++visits[row * 64 + col];
                });
        });
        QCOMPARE(std::count(visits.begin(), visits.end(), 1), long(visits.size()));
    }

    // Two threads calling at once: one gets the pool, the other runs its parts inline; both
    // cover their ranges exactly.
    void concurrentCallersComplete() {
        auto caller = [](std::vector<int>& visits) {
            for (int round = 0; round < 500; ++round)
                parallelFor(2, visits.size(), [&](std::size_t b, std::size_t e) {
                    for (std::size_t k = b; k < e; ++k) ++visits[k];
                });
        };
        std::vector<int> a(1000, 0), b(1000, 0);
        std::thread first(caller, std::ref(a));
        std::thread second(caller, std::ref(b));
        first.join();
        second.join();
        QCOMPARE(std::count(a.begin(), a.end(), 500), 1000L);
        QCOMPARE(std::count(b.begin(), b.end(), 500), 1000L);
    }
};

QTEST_GUILESS_MAIN(TestParallel)
#include "test_parallel.moc"
