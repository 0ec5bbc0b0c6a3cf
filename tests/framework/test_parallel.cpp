// parallelFor: every index runs exactly once, in parts whose boundaries follow the documented
// rule (whole blocks of `grain`, shared out by integer division), on more than one thread
// when asked, with exceptions carried back to the caller, nested and concurrent calls safe.
// (Which thread runs a part varies; what a part covers does not.)

#include <weft/Parallel.h>

#include <QtTest>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace weft;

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
