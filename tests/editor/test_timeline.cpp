// The timeline: the frame cache's bound (the oldest frames dropped, or recording stopped, as
// the status line says); scrubbing to a frame gives exactly the state that was simulated
// there, compared bit for bit with an independent run; an edit made at an earlier frame goes
// on from that frame exactly as a fresh run that makes the edit at that time; Bake and its
// Cancel; the plots' figures against `weft run --stats` of the same scene, and their CSV;
// the cache's export against `weft run --export`.

#include "AnimationExportJob.h"
#include "BakeJob.h"
#include "EditorDocument.h"
#include "MainWindow.h"
#include "PlotData.h"
#include "PlotsDock.h"
#include "ReceivedSignals.h"
#include "TestSupport.h"
#include "TimelineDock.h"

#include <weft/FrameStats.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <cstring>

using namespace weft;
using namespace weft::editor;

namespace {

// Pins on the move from 0.5 s, tearing, xpbd: state besides positions and velocities.
QString tearingScene() { return QString::fromStdString(test::scenePath("tearing.yaml")); }

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Empty when the document's simulation and `other` hold the same bits.
QString difference(EditorDocument& doc, const Simulation& other) {
    return doc.controller().locked([&]() -> QString {
        const Simulation& s = doc.controller().simulation();
        if (s.steps() != other.steps())
            return QString("steps %1 / %2").arg(s.steps()).arg(other.steps());
        const double ta = s.time(), tb = other.time();
        if (std::memcmp(&ta, &tb, sizeof ta) != 0) return "time";
        if (!sameBytes(s.cloth().x, other.cloth().x)) return "positions";
        if (!sameBytes(s.cloth().v, other.cloth().v)) return "velocities";
        if (!sameBytes(s.cloth().invMass, other.cloth().invMass)) return "inverse masses";
        if (s.cloth().removedSprings != other.cloth().removedSprings) return "torn springs";
        return {};
    });
}

struct Fresh {
    Scene scene;
    std::unique_ptr<Simulation> simulation;
    explicit Fresh(const QString& file)
        : scene(loadScene(file.toStdString(), test::plugins())),
          simulation(std::make_unique<Simulation>(scene)) {}
    void steps(int n) {
        for (int s = 0; s < n; ++s) simulation->step();
    }
};

void open(EditorDocument& doc, const QString& file) {
    QString error;
    QVERIFY2(doc.open(file, &error), qPrintable(error));
}

QByteArray readBytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

}  // namespace

class TestTimeline : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() {
        // The settings of a user of this machine stay out of it.
        QCoreApplication::setOrganizationName("WeftTests");
        QCoreApplication::setApplicationName("test_timeline");
        QSettings().clear();
    }

    void theBoundDropsTheOldestFrames() {
        EditorDocument doc(test::plugins());
        open(doc, tearingScene());
        FrameCache& cache = doc.controller().cache();
        const std::size_t perFrame = [&] {
            doc.controller().stepOnce();
            return cache.last()->bytes;
        }();
        cache.setWhenFull(FrameCache::WhenFull::DropOldest);
        cache.setLimit(cache.bytes() + 5 * perFrame + perFrame / 2);
        for (int s = 0; s < 20; ++s) doc.controller().stepOnce();
        QVERIFY(cache.bytes() <= cache.limit());
        QVERIFY2(cache.size() >= 5 && cache.size() <= 8, qPrintable(QString::number(cache.size())));
        QCOMPARE(cache.last()->stats.step, std::int64_t(21));
        QCOMPARE(cache.at(0)->stats.step, std::int64_t(21 - cache.size() + 1));
        QVERIFY(cache.droppedFrames() > 0);
        QVERIFY2(cache.describe().contains("dropping the oldest"), qPrintable(cache.describe()));
        // The first frame kept is still a whole state: scrubbing there gives step 22 - size.
        QVERIFY(doc.controller().seek(0));
        Fresh fresh(tearingScene());
        fresh.steps(int(cache.at(0)->stats.step));
        QVERIFY2(difference(doc, *fresh.simulation).isEmpty(),
                 qPrintable(difference(doc, *fresh.simulation)));
    }

    void theBoundStopsTheCache() {
        EditorDocument doc(test::plugins());
        open(doc, tearingScene());
        FrameCache& cache = doc.controller().cache();
        doc.controller().stepOnce();
        const std::size_t perFrame = cache.last()->bytes;
        cache.setWhenFull(FrameCache::WhenFull::Stop);
        cache.setLimit(cache.bytes() + 3 * perFrame + perFrame / 2);
        for (int s = 0; s < 10; ++s) doc.controller().stepOnce();
        QCOMPARE(cache.size(), 5);  // frames 0 to 4
        QVERIFY(cache.stopped());
        QCOMPARE(doc.controller().cursor(), -1);
        QCOMPARE(doc.controller().stats().steps, std::int64_t(11));  // simulated on, unrecorded
        QVERIFY2(cache.describe().contains("recording stopped"), qPrintable(cache.describe()));
        // An edit at a cached frame drops the later frames and records again from there.
        QVERIFY(doc.controller().seek(2));
        doc.controller().discardFuture();
        QVERIFY(!cache.stopped());
        doc.controller().stepOnce();
        QCOMPARE(cache.size(), 4);
        QCOMPARE(doc.controller().cursor(), 3);
    }

    // A bound the machine cannot give is refused up front: the menu does not offer it, and a
    // saved one (from a larger machine) is lowered to half of what this one gives, said.
    void aBoundBeyondTheMachineIsRefused() {
        qputenv("WEFT_MEMORY_LIMIT", "1G");
        QCOMPARE(largestCacheLimit(), std::size_t(512) << 20);
        QSettings().setValue("frameCache/limitMiB", 4096);
        {
            EditorDocument doc(test::plugins());
            TimelineDock timeline(doc);
            QCOMPARE(doc.controller().cache().limit(), std::size_t(512) << 20);
            QVERIFY2(timeline.limitNote().contains("4.0 GiB") &&
                         timeline.limitNote().contains("the bound is 512 MiB"),
                     qPrintable(timeline.limitNote()));
            int offered = 0, refused = 0;
            for (QAction* action : timeline.findChildren<QAction*>()) {
                if (!action->text().contains("iB")) continue;
                const bool tooLarge = action->text().contains("more than half");
                QCOMPARE(action->isEnabled(), !tooLarge);
                (tooLarge ? refused : offered)++;
            }
            QCOMPARE(offered, 3);  // 64, 256 and 512 MiB
            QCOMPARE(refused, 4);  // 1 to 8 GiB
        }
        qunsetenv("WEFT_MEMORY_LIMIT");
        QSettings().clear();
        EditorDocument doc(test::plugins());
        TimelineDock timeline(doc);
        QVERIFY(timeline.limitNote().isEmpty());
        QCOMPARE(doc.controller().cache().limit(), FrameCache::kDefaultLimit);
    }

    void scrubbingShowsTheStateSimulatedThere() {
        EditorDocument doc(test::plugins());
        open(doc, tearingScene());
        for (int s = 0; s < 60; ++s) doc.controller().stepOnce();
        QCOMPARE(doc.controller().cache().size(), 61);
        Fresh fresh(tearingScene());
        for (int frame : {45, 12, 0, 33}) {
            QVERIFY(doc.controller().seek(frame));
            Fresh independent(tearingScene());
            independent.steps(frame);
            QVERIFY2(difference(doc, *independent.simulation).isEmpty(),
                     qPrintable(QString("frame %1: %2")
                                    .arg(frame)
                                    .arg(difference(doc, *independent.simulation))));
            // The viewport's frame is that state too.
            const ClothFrame shown = doc.controller().frame();
            QCOMPARE(shown.steps, std::int64_t(frame));
            QVERIFY(sameBytes(shown.positions, independent.simulation->cloth().x));
        }
        // Stepping on from a frame before the last replays the cache: the same states.
        QVERIFY(doc.controller().seek(33));
        for (int s = 0; s < 5; ++s) doc.controller().stepOnce();
        QCOMPARE(doc.controller().cursor(), 38);
        QCOMPARE(doc.controller().cache().size(), 61);
        fresh.steps(38);
        QVERIFY2(difference(doc, *fresh.simulation).isEmpty(),
                 qPrintable(difference(doc, *fresh.simulation)));
        doc.controller().stepBack();
        QCOMPARE(doc.controller().cursor(), 37);
    }

    void anEditAtAnEarlierFrameGoesOnFromIt() {
        EditorDocument doc(test::plugins());
        open(doc, tearingScene());
        for (int s = 0; s < 70; ++s) doc.controller().stepOnce();
        QVERIFY(doc.controller().seek(40));  // during the pins' move, before the tear
        Component* gravity = doc.controller().locked([&] { return doc.scene().find("gravity"); });
        QVERIFY(gravity);
        const ParamValue g = Vec3d(0.5, -14.0, 0.0);
        QString error;
        QVERIFY2(doc.setParameter(*gravity, "g", g, &error), qPrintable(error));
        QCOMPARE(doc.controller().cache().size(), 41);  // the later frames went
        for (int s = 0; s < 40; ++s) doc.controller().stepOnce();
        QCOMPARE(doc.controller().cache().size(), 81);

        Fresh fresh(tearingScene());
        fresh.steps(40);
        Component* freshGravity = fresh.scene.find("gravity");
        freshGravity->params().set("g", g);
        freshGravity->attach(fresh.simulation->cloth());
        fresh.steps(40);
        QVERIFY2(difference(doc, *fresh.simulation).isEmpty(),
                 qPrintable(difference(doc, *fresh.simulation)));
        // Undo is an edit too: at frame 60 it goes on from there with the old gravity.
        QVERIFY(doc.controller().seek(60));
        doc.undoStack().undo();
        QCOMPARE(doc.controller().cache().size(), 61);
        for (int s = 0; s < 10; ++s) doc.controller().stepOnce();
        fresh.simulation->restore(*doc.controller().cache().at(60)->snapshot);
        freshGravity->params().set("g", Vec3d(0, -9.81, 0));
        freshGravity->attach(fresh.simulation->cloth());
        fresh.steps(10);
        QVERIFY2(difference(doc, *fresh.simulation).isEmpty(),
                 qPrintable(difference(doc, *fresh.simulation)));
    }

    void bakesAndCancels() {
        MainWindow window(test::plugins());
        QVERIFY(window.openFile(tearingScene(), true));
        BakeJob* job = window.timeline().startBake(1.0, true);
        QVERIFY(job);
        test::ReceivedSignals<bool, QString> finished(job, &BakeJob::finished);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        QVERIFY2(std::get<0>(finished.emissions[0]),
                 qPrintable(std::get<1>(finished.emissions[0])));
        FrameCache& cache = window.document().controller().cache();
        QCOMPARE(cache.size(), 61);  // 1 s at 60 Hz and frame 0
        QCOMPARE(window.document().controller().cursor(), 60);
        // Baked frames are the run's own states.
        Fresh fresh(tearingScene());
        fresh.steps(60);
        QVERIFY(difference(window.document(), *fresh.simulation).isEmpty());

        // A long bake, cancelled after it began: the frames baked so far stay, whole.
        BakeJob* longJob = window.timeline().startBake(1000.0, true);
        QVERIFY(longJob);
        test::ReceivedSignals<bool, QString> ended(longJob, &BakeJob::finished);
        test::ReceivedSignals<double> progressed(longJob, &BakeJob::progressed);
        QTRY_VERIFY_WITH_TIMEOUT(progressed.count() > 0 && cache.size() > 61, 30000);
        longJob->cancel();
        QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 30000);
        QVERIFY(!std::get<0>(ended.emissions[0]));
        QVERIFY2(std::get<1>(ended.emissions[0]).contains("cancelled"),
                 qPrintable(std::get<1>(ended.emissions[0])));
        const int frames = cache.size();
        QVERIFY(frames > 61 && frames < 60000);
        QCOMPARE(window.document().controller().cursor(), frames - 1);
        QCOMPARE(cache.last()->stats.step, std::int64_t(frames - 1));
        QVERIFY(!window.document().controller().isPlaying());
    }

    void closingTheWindowStopsABake() {
        auto window = std::make_unique<MainWindow>(test::plugins());
        QVERIFY(window->openFile(tearingScene(), true));
        QVERIFY(window->timeline().startBake(1000.0, true));
        QTRY_VERIFY_WITH_TIMEOUT(window->document().controller().cache().size() > 3, 30000);
        window.reset();  // the bake's thread ends before the document goes
    }

    void thePlotsAreWhatWeftRunStatsWrites() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("stats.csv");
        const test::CliResult run = test::runCli({"run", tearingScene(), "--steps", "80", "--every",
                                                  "1", "--stats", csv, "--quiet"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        const QStringList cli = QString::fromUtf8(readBytes(csv)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(cli.size(), 82);  // header and steps 0 to 80

        EditorDocument doc(test::plugins());
        open(doc, tearingScene());
        for (int s = 0; s < 80; ++s) doc.controller().stepOnce();
        PlotsDock plots(doc.controller());
        plots.refresh();
        QCOMPARE(plots.data().size(), 81);
        const QStringList editor = plots.data().csv().split('\n', Qt::SkipEmptyParts);
        QCOMPARE(editor.size(), 82);
        QCOMPARE(editor[0], cli[0] + ",total_energy,steps_per_second");
        for (int r = 1; r < cli.size(); ++r) {
            // The same figures in the same format, then the total and the rate.
            QVERIFY2(editor[r].startsWith(cli[r] + ","),
                     qPrintable(QString("row %1:\n%2\n%3").arg(r).arg(editor[r], cli[r])));
            const QStringList cells = editor[r].split(',');
            QCOMPARE(cells.size(), 11);
            // Printed to 9 digits each: the sum of the printed parts within their rounding.
            const double total = cells[3].toDouble() + cells[4].toDouble();
            QVERIFY2(std::abs(cells[9].toDouble() - total) <= 1e-8 * (1 + std::abs(total)),
                     qPrintable(editor[r]));
        }
        // Some springs tore within the 80 steps? The figure says so as the CLI's does.
        const auto torn = plots.points(PlotData::TornSprings);
        QCOMPARE(torn.size(), 81);
        QCOMPARE(torn.last().y(), double(plots.data().stats(80).tornSprings));
        // The series follow the cursor; their values at it are the frame's.
        QVERIFY(doc.controller().seek(30));
        plots.refresh();
        QCOMPARE(plots.cursorTime(), plots.data().time(30));
        Fresh at30(tearingScene());
        at30.steps(30);
        QCOMPARE(plots.points(PlotData::Kinetic).at(30).y(),
                 measureFrame(*at30.simulation).kineticEnergy);
    }

    void theCsvFileHoldsEveryFrame() {
        EditorDocument doc(test::plugins());
        open(doc, tearingScene());
        for (int s = 0; s < 12; ++s) doc.controller().stepOnce();
        PlotsDock plots(doc.controller());
        QTemporaryDir dir;
        const QString path = dir.filePath("plots.csv");
        QString error;
        QVERIFY2(plots.exportCsv(path, &error), qPrintable(error));
        const QStringList lines =
            QString::fromUtf8(readBytes(path)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 14);
        QCOMPARE(lines[0], QString("frame,step,time,kinetic_energy,potential_energy,max_strain,"
                                   "mean_abs_strain,torn_springs,lowest_y,total_energy,"
                                   "steps_per_second"));
        for (int r = 1; r < lines.size(); ++r) {
            const QStringList cells = lines[r].split(',');
            QCOMPARE(cells.size(), 11);
            QCOMPARE(cells[0].toInt(), r - 1);
            QCOMPARE(cells[1].toInt(), r - 1);
            QVERIFY(std::abs(cells[2].toDouble() - (r - 1) / 60.0) < 1e-6);
        }
        const QString png = dir.filePath("plots.png");
        QVERIFY(plots.exportPng(png));
        QVERIFY(QImage(png).width() > 0);
    }

    void theCacheExportsWhatWeftRunExports() {
        QTemporaryDir dir;
        const QString cli = dir.filePath("cli.pc2");
        const test::CliResult run = test::runCli({"run", tearingScene(), "--steps", "40", "--every",
                                                  "2", "--export", cli, "--quiet"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));

        MainWindow window(test::plugins());
        QVERIFY(window.openFile(tearingScene(), true));
        for (int s = 0; s < 40; ++s) window.document().controller().stepOnce();
        AnimationExportSettings settings;
        settings.path = dir.filePath("cache.pc2").toStdString();
        settings.startTime = 0;
        settings.endTime = 40 / 60.0;
        settings.options.frameRate = 30;  // every 2 steps at 60 Hz
        AnimationExportJob* job = window.timeline().startCacheExport(settings, true);
        QVERIFY(job);
        test::ReceivedSignals<bool, QString> finished(job, &AnimationExportJob::finished);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QVERIFY2(std::get<0>(finished.emissions[0]),
                 qPrintable(std::get<1>(finished.emissions[0])));
        const QByteArray expected = readBytes(cli);
        QVERIFY(!expected.isEmpty());
        QCOMPARE(readBytes(dir.filePath("cache.pc2")), expected);
    }
};

QTEST_MAIN(TestTimeline)
#include "test_timeline.moc"
