// Every scene of scenes/ (not scenes/bench) run for 10^5 steps, or for at least 5000 steps
// and half a minute: the state stays finite and
// the cloth in one piece, and memory stays flat. At the scenes' step of 1/60 s that is
// 1667 simulated seconds, far past the few seconds the other tests simulate, so that a slow
// drift, a per-step allocation that is never given back or a cache that grows with time
// shows up.
//
// WEFT_LONGRUN_STEPS overrides the number of steps. The run is the suite's heaviest, so it
// runs once, in the release build, not under the sanitizers (docs/reliability.md).

#include "TestSupport.h"

#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <QDir>
#include <QElapsedTimer>
#include <QtTest>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <malloc.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define WEFT_SANITIZER_HEAP 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WEFT_SANITIZER_HEAP 1
#endif
#endif
#ifdef WEFT_SANITIZER_HEAP
// From the sanitizer runtime (declared in Clang's sanitizer/allocator_interface.h, which GCC
// does not install).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

using namespace weft;

namespace {

constexpr long kDefaultSteps = 100000;
// Memory is sampled after the warm-up (every cache sized, every lazy allocation made) and at
// the end.
constexpr long kWarmUpSteps = 1000;
// Heap growth allowed between the samples: 64 KiB over 99000 steps is less than one byte
// per step, so any allocation kept per step fails. Fragmentation of the allocator's free
// lists moves the figure by a few kilobytes at most.
constexpr long kHeapSlackBytes = 64 * 1024;
// Resident set growth allowed: 256 pages of 4 KiB.
constexpr long kResidentSlackBytes = 1024 * 1024;
// A scene stops early once it has run this many steps and this long, so that the suite stays
// bounded: the 4000 steps after the warm-up still put any allocation kept per step (glibc's
// smallest block is 32 bytes) past the heap slack.
constexpr long kStepsBeforeWallLimit = 5000;
constexpr qint64 kWallLimitMs = 30000;

long stepsToRun() {
    if (const char* text = std::getenv("WEFT_LONGRUN_STEPS")) {
        const long steps = std::strtol(text, nullptr, 10);
        if (steps > kWarmUpSteps) return steps;
    }
    return kDefaultSteps;
}

// Bytes the program holds on the heap: the sanitizer's allocator under AddressSanitizer
// (which replaces malloc), glibc's count otherwise.
long heapBytes() {
#ifdef WEFT_SANITIZER_HEAP
    return long(__sanitizer_get_current_allocated_bytes());
#else
    return long(mallinfo2().uordblks);
#endif
}

// Resident set size from /proc/self/statm (second field, in pages).
long residentBytes() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * sysconf(_SC_PAGESIZE);
}

}  // namespace

class TestLongRuns : public QObject {
    Q_OBJECT
private slots:
    void everyScene_data() {
        QTest::addColumn<QString>("file");
        const QDir dir(QString::fromStdString(test::scenePath("")));
        const QStringList files = dir.entryList({"*.yaml"}, QDir::Files, QDir::Name);
        QVERIFY(files.contains("default.yaml"));
        for (const QString& name : files) QTest::newRow(qPrintable(name)) << dir.filePath(name);
    }

    void everyScene() {
        QFETCH(QString, file);
        const long steps = stepsToRun();
        Scene scene;
        try {
            scene = loadScene(file.toStdString(), test::plugins());
        } catch (const SceneError& e) {
            QFAIL(e.what());
        }
        Simulation simulation(scene);
        const std::size_t particles = simulation.cloth().particleCount();
        const std::size_t springs = simulation.cloth().springs.size();
        QElapsedTimer timer;
        timer.start();
        long heapAfterWarmUp = 0, residentAfterWarmUp = 0;
        long taken = 0;
        // A shortened run (the sanitizer preset) may stop early too, past half its steps.
        const long enough =
            std::min(kStepsBeforeWallLimit, std::max(kWarmUpSteps + 1000, steps / 2));
        try {
            for (long s = 0; s < steps; ++s, ++taken) {
                if (s >= enough && timer.elapsed() > kWallLimitMs) break;
                if (s == kWarmUpSteps) {
                    heapAfterWarmUp = heapBytes();
                    residentAfterWarmUp = residentBytes();
                }
                simulation.step();  // throws on a non-finite state
            }
        } catch (const SimulationError& e) {
            QFAIL(e.what());
        }
        const long heapGrowth = heapBytes() - heapAfterWarmUp;
        const long residentGrowth = residentBytes() - residentAfterWarmUp;
        qInfo("%ld steps (%.0f simulated s) in %.1f s wall; heap %ld KiB, growth %ld B; "
              "resident %ld KiB, growth %ld KiB",
              taken, simulation.time(), timer.elapsed() / 1000.0, heapAfterWarmUp / 1024,
              heapGrowth, residentAfterWarmUp / 1024, residentGrowth / 1024);

        const Cloth& cloth = simulation.cloth();
        QCOMPARE(cloth.particleCount(), particles);
        QVERIFY(cloth.springs.size() <= springs);  // tearing removes, nothing adds
        std::string where;
        QVERIFY2(isFinite(cloth, &where), where.c_str());
        const ClothStats stats = measure(cloth);
        QVERIFY(std::isfinite(stats.kineticEnergy));
        // As in the two-second test (tests/scenes): a cloth that blew apart has springs at many
        // times their rest length; a torn one keeps none past its tearing ratio (at most 1.5).
        QVERIFY2(stats.maxStrain < 1.0, qPrintable(QString("max strain %1").arg(stats.maxStrain)));

        QVERIFY2(heapGrowth <= kHeapSlackBytes,
                 qPrintable(QString("the heap grew by %1 bytes").arg(heapGrowth)));
#ifndef WEFT_SANITIZER_HEAP
        // AddressSanitizer holds freed memory in quarantine, so its resident set is no measure.
        QVERIFY2(residentGrowth <= kResidentSlackBytes,
                 qPrintable(QString("the resident set grew by %1 KiB").arg(residentGrowth / 1024)));
#endif
    }
};

QTEST_GUILESS_MAIN(TestLongRuns)
#include "test_long_runs.moc"
