// Autosave and crash recovery. The pieces: the recovery file's JSON (read back exactly, and
// every kind of bad file refused with a reason), its atomic write (a write that fails part way
// leaves the old file whole and no temporary), the interval and its setting, writing only
// when something changed, writing at once after a structural edit, the sessions' locks, and
// the command line's edits. Then the whole: a real weft-editor, started as a child process
// with a short autosave interval, opens a scene, edits it from its command line, simulates,
// and is killed with SIGKILL; a window of this process finds its recovery file, shows the
// Recover Scene dialog, and Recover gives exactly those edits and that time. Discard deletes
// a file, Later keeps it, a file that does not load changes nothing, the recovery of an
// editor still running is never offered, a clean exit leaves no file, and --recovery answers
// for a script.

#include "ChildProcess.h"
#include "CommandLineEdits.h"
#include "EditorDocument.h"
#include "MainWindow.h"
#include "ReceivedSignals.h"
#include "RecoveryDialog.h"
#include "RecoveryFile.h"
#include "RecoverySessions.h"
#include "SceneAutosave.h"
#include "TestSupport.h"

#include <weft/ClothParameters.h>
#include <weft/SceneIO.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QInputDialog>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>
#include <csignal>
#include <cstring>
#include <functional>
#include <memory>
#include <sys/types.h>

using namespace weft;
using namespace weft::editor;

namespace {

// A small cloth that the child simulates in real time with room to spare, and that a bake
// takes back to a second in a moment: pins, gravity and springs to edit.
const char* kScene = R"(weft: 1
name: Recovery test
cloth:
  grid: {rows: 8, cols: 8, width: 1.0, height: 1.0, origin: [0, 1, 0], plane: xy}
  mass: 2.0
  springs:
    structural: {stiffness: 200, damping: 0.5}
    shear: {stiffness: 20, damping: 0.1}
    bend: {stiffness: 2, damping: 0.05}
integrator: {type: semi_implicit_euler, dt: 0.002}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
constraints:
  - {type: pins, select: top_corners}
)";

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

QStringList recoveryFiles(const QString& folder) {
    return QDir(folder).entryList({"*.json"}, QDir::Files, QDir::Name);
}

// Runs `answer` on the next modal dialog of type D once it shows (exec() blocks the test);
// stops looking when it goes out of scope.
template <class D>
class NextDialog {
public:
    explicit NextDialog(std::function<void(D*)> answer) {
        timer_.setInterval(10);
        QObject::connect(&timer_, &QTimer::timeout, [this, answer] {
            // A dialog being closed may still be the active one for a moment.
            auto* dialog = qobject_cast<D*>(QApplication::activeModalWidget());
            if (!dialog || !dialog->isVisible()) return;
            timer_.stop();
            shown = true;
            answer(dialog);
        });
        timer_.start();
    }
    bool shown = false;

private:
    QTimer timer_;
};

RecoveryRecord sampleRecord() {
    RecoveryRecord record;
    record.written = QDateTime(QDate(2026, 3, 14), QTime(15, 9, 26, 535), Qt::UTC);
    record.pid = 4242;
    record.sceneName = "Recovery test";
    record.displayName = "scene.yaml";
    record.filePath = "/scenes/scene.yaml";
    record.baseFile = "/scenes/scene.yaml";
    record.time = 0.1 + 0.2;  // not a short decimal: the text must give these bits back
    record.steps = 60;
    record.sceneYaml = kScene;
    return record;
}

// A weft-editor of this build in a child process, with this test's data and settings
// folders. The editor's window needs OpenGL, which the offscreen platform lacks (the window
// does not survive being shown there): it runs on its own X server, under xvfb-run as the
// render tests do. xvfb-run is its parent, so its pid is looked up among xvfb-run's children.
class ChildEditor {
public:
    explicit ChildEditor(const QStringList& arguments) {
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert("QT_QPA_PLATFORM", "xcb");
        process_.setProcessEnvironment(environment);
        process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        const QString xvfbRun = QStandardPaths::findExecutable("xvfb-run");
        if (xvfbRun.isEmpty()) return;
        process_.start(xvfbRun, QStringList{"-a", "-s", "-screen 0 1280x1024x24",
                                            QStringLiteral(WEFT_EDITOR_PATH)} +
                                    arguments);
    }
    ~ChildEditor() {
        if (process_.state() == QProcess::NotRunning) return;
        if (editor_ > 0) {
            ::kill(static_cast<pid_t>(editor_), SIGKILL);
        } else {
            process_.terminate();  // xvfb-run stops its server as it goes
        }
        process_.waitForFinished(20000);
    }
    // The editor's pid once it runs, or 0 after 20 s.
    qint64 start() {
        if (!process_.waitForStarted(10000)) return 0;
        const QString editor = QFileInfo(QStringLiteral(WEFT_EDITOR_PATH)).canonicalFilePath();
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 20000 && process_.state() == QProcess::Running) {
            const qint64 parent = process_.processId();
            QFile children(QString("/proc/%1/task/%1/children").arg(parent));
            if (children.open(QIODevice::ReadOnly))
                for (const QByteArray& word : children.readAll().split(' ')) {
                    const qint64 child = word.trimmed().toLongLong();
                    if (child > 0 &&
                        QFileInfo(QString("/proc/%1/exe").arg(child)).canonicalFilePath() == editor)
                        return editor_ = child;
                }
            QTest::qWait(20);
        }
        return 0;
    }
    qint64 pid() const { return editor_; }
    // SIGKILL, as a crash ends it: nothing of the editor runs after. xvfb-run then ends with
    // the editor's status, 128 + 9.
    bool killHard() {
        if (editor_ <= 0 || ::kill(static_cast<pid_t>(editor_), SIGKILL) != 0) return false;
        return process_.waitForFinished(20000) && process_.exitCode() == 128 + SIGKILL;
    }

private:
    QProcess process_;
    qint64 editor_ = 0;
};

// The record of `pid`'s recovery file in `folder` once `ready` holds for it, or nullopt after
// `timeoutMs`.
std::optional<RecoveryRecord> waitForRecovery(
    const QString& folder, qint64 pid, const std::function<bool(const RecoveryRecord&)>& ready,
    int timeoutMs = 30000) {
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < timeoutMs) {
        for (const QString& name : recoveryFiles(folder)) {
            if (!name.startsWith(QString::number(pid) + "-")) continue;
            auto record = readRecoveryFile(QDir(folder).filePath(name), nullptr);
            if (record && ready(*record)) return record;
        }
        QTest::qWait(50);
    }
    return std::nullopt;
}

}  // namespace

class TestRecovery : public QObject {
    Q_OBJECT

    QTemporaryDir home_;
    QString scenePath_;
    QString folder_;

    Component& component(EditorDocument& doc, const std::string& name) {
        return *doc.controller().locked([&] { return doc.scene().find(name); });
    }

    // A record as autosave writes it, placed in the folder as the file of an editor that is
    // gone (no lock held).
    QString placeOrphan(const QString& id, const RecoveryRecord& record) {
        QDir().mkpath(folder_);
        const QString path = QDir(folder_).filePath(id + ".json");
        QString error;
        if (!writeRecoveryFile(path, record, &error)) qWarning("%s", qPrintable(error));
        return path;
    }

    void clearFolder() {
        QDir folder(folder_);
        for (const QString& name : folder.entryList(QDir::Files | QDir::Hidden))
            folder.remove(name);
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(home_.isValid());
        // The editor's names, so that this process's windows and the child editors share the
        // recovery folder and settings, both in this test's own folders.
        qputenv("XDG_DATA_HOME", QFile::encodeName(home_.filePath("data")));
        qputenv("XDG_CONFIG_HOME", QFile::encodeName(home_.filePath("config")));
        QCoreApplication::setOrganizationName("Weft");
        QCoreApplication::setApplicationName("weft-editor");
        folder_ = defaultRecoveryFolder();
        QVERIFY2(folder_.startsWith(home_.path()), qPrintable(folder_));
        QVERIFY2(QSettings().fileName().startsWith(home_.path()),
                 qPrintable(QSettings().fileName()));
        scenePath_ = home_.filePath("scene.yaml");
        QFile scene(scenePath_);
        QVERIFY(scene.open(QIODevice::WriteOnly));
        scene.write(kScene);
    }

    void init() { clearFolder(); }

    // Before any simulation thread runs: the check forks.
    void aFailedWriteLeavesTheOldFileWhole() {
        QTemporaryDir dir;
        const QString path = dir.filePath("session.json");
        const RecoveryRecord old = sampleRecord();
        QString error;
        QVERIFY2(writeRecoveryFile(path, old, &error), qPrintable(error));
        const QByteArray before = recoveryJson(old);
        // A record larger than the file size limit: the write fails part way (EFBIG), as on
        // a full disk.
        RecoveryRecord big = old;
        big.sceneYaml = std::string(200000, '#');
        test::ChildLimits limits;
        limits.fileSizeLimit = 65536;
        const test::ChildResult child = test::runInChild(limits, [&]() -> std::string {
            QString why;
            if (writeRecoveryFile(path, big, &why)) return "the write past the limit succeeded";
            if (!why.contains(path))
                return "the message does not name the file: " + why.toStdString();
            return {};
        });
        QVERIFY2(child.report.empty(), child.report.c_str());
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
                 QStringList{"session.json"});
        // A folder that does not exist: refused with the file named.
        QVERIFY(!writeRecoveryFile(dir.filePath("missing/session.json"), old, &error));
        QVERIFY2(error.contains("missing/session.json"), qPrintable(error));
    }

    void theRecordReadsBackExactly() {
        const RecoveryRecord record = sampleRecord();
        QString error;
        const auto read = parseRecoveryJson(recoveryJson(record), &error);
        QVERIFY2(read, qPrintable(error));
        QVERIFY(read->sameContent(record));
        QVERIFY(sameBits(read->time, record.time));
        QCOMPARE(read->written, record.written);
        QCOMPARE(read->pid, record.pid);
        QCOMPARE(read->sceneYaml, record.sceneYaml);
        // sameContent sees each field.
        RecoveryRecord other = record;
        other.time = std::nextafter(record.time, 1.0);
        QVERIFY(!other.sameContent(record));
        other = record;
        other.sceneYaml += "\n";
        QVERIFY(!other.sameContent(record));
        other = record;
        other.written = other.written.addSecs(5);
        other.pid = 1;
        QVERIFY(other.sameContent(record));  // when and who are not content
    }

    void badRecoveryFilesAreRefusedWithAReason_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("reason");
        QTest::newRow("empty") << QByteArray() << "not a recovery file";
        QTest::newRow("cut short")
            << recoveryJson(sampleRecord()).left(80) << "not a recovery file";
        QTest::newRow("an array") << QByteArray("[1, 2]") << "no JSON object";
        QTest::newRow("no version") << QByteArray("{\"scene\": \"weft: 1\"}") << "weft_recovery";
        QTest::newRow("a later version")
            << QByteArray("{\"weft_recovery\": 2}") << "recovery format 2, this editor reads 1";
        QByteArray noScene = recoveryJson(sampleRecord());
        noScene.replace("\"scene\":", "\"scenery\":");
        QTest::newRow("no scene") << noScene << "lacks scene";
        QByteArray textTime = recoveryJson(sampleRecord());
        textTime.replace("\"time\": 0.30000000000000004", "\"time\": \"soon\"");
        QTest::newRow("a time that is text") << textTime << "lacks time";
        QByteArray negative = recoveryJson(sampleRecord());
        negative.replace("\"time\": 0.30000000000000004", "\"time\": -1");
        QTest::newRow("a negative time") << negative << "negative";
        QByteArray badDate = recoveryJson(sampleRecord());
        badDate.replace("2026-03-14T15:09:26.535Z", "yesterday");
        QTest::newRow("a date that is none") << badDate << "not a date";
    }
    void badRecoveryFilesAreRefusedWithAReason() {
        QFETCH(QByteArray, json);
        QFETCH(QString, reason);
        QString error;
        QVERIFY(!parseRecoveryJson(json, &error));
        QVERIFY2(error.contains(reason), qPrintable(error));
    }

    void theIntervalAndItsSetting() {
        QSettings().remove("autosave/intervalSeconds");
        QCOMPARE(SceneAutosave::savedInterval(), 60.0);
        SceneAutosave::saveInterval(7);
        QCOMPARE(SceneAutosave::savedInterval(), 7.0);
        for (const QVariant& bad : {QVariant("often"), QVariant(-3), QVariant(1e9)}) {
            QSettings().setValue("autosave/intervalSeconds", bad);
            QCOMPARE(SceneAutosave::savedInterval(), 60.0);
        }
        SceneAutosave::saveInterval(7);

        EditorDocument doc(test::plugins());
        QTemporaryDir dir;
        SceneAutosave autosave(doc, dir.filePath("recovery"));
        QCOMPARE(autosave.interval(), 7.0);  // the setting's
        QVERIFY(autosave.setInterval(0.001));
        QCOMPARE(autosave.interval(), SceneAutosave::kMinInterval);
        QVERIFY(!autosave.setInterval(std::nan("")));
        QCOMPARE(autosave.interval(), SceneAutosave::kMinInterval);

        // A parameter's value waits for the interval, then is written without being asked.
        QString error;
        QVERIFY2(doc.open(scenePath_, &error), qPrintable(error));
        QVERIFY(autosave.setInterval(0.5));
        QTRY_COMPARE(autosave.writeCount(), 1);  // opening is structural: at once
        QVERIFY(doc.setParameter(component(doc, "gravity"), "g", Vec3d(0, -2, 0)));
        QCoreApplication::processEvents();
        QCOMPARE(autosave.writeCount(), 1);
        QTRY_COMPARE_WITH_TIMEOUT(autosave.writeCount(), 2, 5000);
        const auto record = readRecoveryFile(autosave.recoveryPath(), &error);
        QVERIFY2(record, qPrintable(error));
        const Scene written =
            parseScene(record->sceneYaml, scenePath_.toStdString(), test::plugins());
        QCOMPARE(written.find("gravity")->params().getVec3("g"), Vec3d(0, -2, 0));
        QSettings().remove("autosave/intervalSeconds");
    }

    void theIntervalIsEditableInTheWindow() {
        QSettings().remove("autosave/intervalSeconds");
        MainWindow window(test::plugins());
        QAction* action = window.findChild<QAction*>("autosaveInterval");
        QVERIFY(action);
        NextDialog<QInputDialog> answer([](QInputDialog* dialog) {
            QCOMPARE(dialog->intValue(), 60);
            dialog->setIntValue(15);
            dialog->accept();
        });
        action->trigger();
        QVERIFY(answer.shown);
        QCOMPARE(window.autosave().interval(), 15.0);
        QCOMPARE(SceneAutosave::savedInterval(), 15.0);  // kept for the next session
        QSettings().remove("autosave/intervalSeconds");
    }

    void writesOnlyWhenSomethingChanged() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(scenePath_, &error), qPrintable(error));
        QTemporaryDir dir;
        SceneAutosave autosave(doc, dir.filePath("recovery"));
        QVERIFY(autosave.setInterval(3600));
        QVERIFY(!QFile::exists(autosave.recoveryPath()));  // nothing before the first write
        QVERIFY(autosave.writeIfChanged(&error));
        const QByteArray first = [&] {
            QFile file(autosave.recoveryPath());
            return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
        }();
        QVERIFY(!first.isEmpty());
        QTest::qWait(20);  // a later write would have a later time in it
        QVERIFY(!autosave.writeIfChanged(&error));
        QVERIFY(!autosave.writeIfChanged(&error));
        QCOMPARE(autosave.writeCount(), 1);
        QFile file(autosave.recoveryPath());
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), first);
        file.close();

        QVERIFY(doc.setParameter(component(doc, "gravity"), "g", Vec3d(0, -3, 0)));
        QVERIFY(autosave.writeIfChanged(&error));
        QVERIFY(!autosave.writeIfChanged(&error));
        // The simulated time is content too.
        doc.controller().stepOnce();
        QVERIFY(autosave.writeIfChanged(&error));
        auto record = readRecoveryFile(autosave.recoveryPath(), &error);
        QVERIFY2(record, qPrintable(error));
        QCOMPARE(record->steps, std::int64_t(1));
        QVERIFY(sameBits(record->time, 0.002));
        QCOMPARE(record->filePath, QFileInfo(scenePath_).absoluteFilePath());
        QCOMPARE(record->sceneName, QString("Recovery test"));
        QCOMPARE(record->pid, QCoreApplication::applicationPid());
        QVERIFY(!autosave.writeIfChanged(&error));
        QCOMPARE(autosave.writeCount(), 3);

        // A clean exit: the file and its lock go, and nothing is written after.
        autosave.remove();
        QVERIFY(QDir(dir.filePath("recovery")).entryList(QDir::Files | QDir::Hidden).isEmpty());
        doc.controller().stepOnce();
        QVERIFY(!autosave.writeIfChanged(&error));
        QVERIFY(!QFile::exists(autosave.recoveryPath()));
    }

    void structuralEditsAreWrittenAtOnce() {
        EditorDocument doc(test::plugins());
        QTemporaryDir dir;
        SceneAutosave autosave(doc, dir.filePath("recovery"));
        QVERIFY(autosave.setInterval(3600));
        QString error;
        QVERIFY2(doc.open(scenePath_, &error), qPrintable(error));
        QTRY_COMPARE(autosave.writeCount(), 1);
        const auto lastScene = [&] {
            const auto record = readRecoveryFile(autosave.recoveryPath(), nullptr);
            return record ? parseScene(record->sceneYaml, scenePath_.toStdString(), test::plugins())
                          : Scene();
        };
        Component* wind = doc.addComponent("wind", &error);
        QVERIFY2(wind, qPrintable(error));
        QTRY_COMPARE(autosave.writeCount(), 2);
        QVERIFY(lastScene().find("wind"));
        QVERIFY2(doc.setVertexPinned(9, true, &error), qPrintable(error));
        QTRY_COMPARE(autosave.writeCount(), 3);
        QVERIFY(lastScene().find("pins")->params().getIntList("vertices") == IntList{9});
        doc.moveComponent(*wind, -2);
        QTRY_COMPARE(autosave.writeCount(), 4);
        QCOMPARE(lastScene().forces.front()->name(), std::string("wind"));
        doc.setEnabled(*wind, false);
        QTRY_COMPARE(autosave.writeCount(), 5);
        QVERIFY(!lastScene().find("wind")->enabled());
        doc.removeComponent(*wind);
        QTRY_COMPARE(autosave.writeCount(), 6);
        QVERIFY(!lastScene().find("wind"));
        ClothSpec cloth = doc.cloth();
        setClothField(cloth, "grid.rows", std::int64_t(6));
        QVERIFY2(doc.setCloth(cloth, &error), qPrintable(error));
        QTRY_COMPARE(autosave.writeCount(), 7);
        QCOMPARE(lastScene().cloth.grid->rows, 6);
        doc.undoStack().undo();  // the cloth back: its undo is structural too
        QTRY_COMPARE(autosave.writeCount(), 8);
        QCOMPARE(lastScene().cloth.grid->rows, 8);
        // A parameter's value is not structural: it waits.
        QVERIFY(doc.setParameter(component(doc, "gravity"), "g", Vec3d(0, -1, 0)));
        QTest::qWait(200);
        QCOMPARE(autosave.writeCount(), 8);
    }

    void sessionsOfRunningEditorsAreNotOrphans() {
        QTemporaryDir dir;
        const QString folder = dir.filePath("recovery");
        auto running = std::make_unique<RecoverySession>(folder);
        QString error;
        QVERIFY2(running->lock(&error), qPrintable(error));
        QVERIFY(writeRecoveryFile(running->recoveryPath(), sampleRecord(), &error));
        // Its lock is held (here by this process, through another descriptor, as another
        // editor would hold it): not an orphan.
        QVERIFY(findOrphanedRecoveries(folder).empty());
        // A file without a lock is an editor's that is gone.
        const QString gone = QDir(folder).filePath("1-0000abcd.json");
        QVERIFY(writeRecoveryFile(gone, sampleRecord(), &error));
        {
            std::vector<OrphanedRecovery> orphans = findOrphanedRecoveries(folder);
            QCOMPARE(orphans.size(), std::size_t(1));
            QCOMPARE(orphans.front().path(), gone);
            // While it is offered, another editor starting does not offer it too.
            QVERIFY(findOrphanedRecoveries(folder).empty());
        }
        QCOMPARE(findOrphanedRecoveries(folder).size(), std::size_t(1));  // Later: still there
        findOrphanedRecoveries(folder).front().discard();
        QVERIFY(!QFile::exists(gone));
        QVERIFY(!QFile::exists(QDir(folder).filePath("1-0000abcd.lock")));
        QVERIFY(QFile::exists(running->recoveryPath()));
        // A clean end removes its own files only.
        const QString own = running->recoveryPath();
        running.reset();
        QVERIFY(!QFile::exists(own));
        QVERIFY(QDir(folder).entryList(QDir::Files | QDir::Hidden).isEmpty());
    }

    void commandLineEditsAreUndoableEdits() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(scenePath_, &error), qPrintable(error));
        QVERIFY(applyAssignment(doc, "gravity.g=0,-4.5,0", &error));
        QVERIFY(applyAssignment(doc, "springs.stiffness_scale=1.5", &error));
        QVERIFY2(applyPin(doc, "5", &error), qPrintable(error));
        QVERIFY2(applyAssignment(doc, "cloth.grid.cols=10", &error), qPrintable(error));
        QVERIFY2(applyAssignment(doc, "gravity.enabled=false", &error), qPrintable(error));
        QCOMPARE(doc.undoStack().count(), 5);
        QVERIFY(doc.isModified());
        doc.controller().locked([&] {
            QCOMPARE(doc.scene().find("gravity")->params().getVec3("g"), Vec3d(0, -4.5, 0));
            QCOMPARE(doc.scene().find("springs")->params().getReal("stiffness_scale"), 1.5);
            QVERIFY(doc.controller().simulation().cloth().isPinned(5));
            QCOMPARE(doc.scene().cloth.grid->cols, 10);
            QVERIFY(!doc.scene().find("gravity")->enabled());
        });
        // Refused with a reason, and nothing changes.
        const struct {
            const char* text;
            const char* reason;
        } bad[] = {{"gravity", "expected NAME.PARAM=VALUE"},
                   {"storm.g=1", "no component named 'storm'"},
                   {"gravity.h=1", "gravity"},
                   {"gravity.g=sideways", "gravity.g"},
                   {"cloth.grid.rows=1", "grid"},
                   {"integrator.dt=-1", "dt"}};
        for (const auto& b : bad) {
            error.clear();
            QVERIFY2(!applyAssignment(doc, b.text, &error), b.text);
            QVERIFY2(error.startsWith(QString("--set ") + b.text + ": "), qPrintable(error));
            QVERIFY2(error.contains(b.reason), qPrintable(error));
        }
        QVERIFY(!applyPin(doc, "five", &error));
        QVERIFY2(error.contains("not a vertex index"), qPrintable(error));
        QVERIFY(!applyPin(doc, "100000", &error));
        QVERIFY2(error.contains("100000"), qPrintable(error));
        QCOMPARE(doc.undoStack().count(), 5);
        doc.controller().locked([&] {
            QCOMPARE(doc.scene().find("gravity")->params().getVec3("g"), Vec3d(0, -4.5, 0));
            QCOMPARE(doc.scene().cloth.grid->rows, 8);
        });
    }

    // The whole story, with a real editor that crashes.
    void aKilledEditorIsRecoveredWithItsEdits() {
        ChildEditor child({scenePath_, "--autosave-interval", "0.2", "--set", "gravity.g=0,-4.5,0",
                           "--set", "springs.stiffness_scale=1.5", "--pin", "5"});
        QVERIFY2(child.start() > 0, "the editor did not start (is xvfb-run installed?)");
        // Written after the edits, with a second of simulation behind it.
        const auto record = waitForRecovery(folder_, child.pid(),
                                            [](const RecoveryRecord& r) { return r.time >= 1.0; });
        QVERIFY2(record, "the child wrote no recovery file with a second simulated");
        QVERIFY(child.killHard());
        QCOMPARE(recoveryFiles(folder_).size(), 1);
        // What the child's file holds, as a last write before the kill left it.
        const QString orphanPath = QDir(folder_).filePath(recoveryFiles(folder_).front());
        QString error;
        const auto last = readRecoveryFile(orphanPath, &error);
        QVERIFY2(last, qPrintable(error));
        QVERIFY(last->time >= record->time);
        QCOMPARE(last->filePath, QFileInfo(scenePath_).absoluteFilePath());

        MainWindow window(test::plugins());
        QVERIFY(window.newScene(true));
        QString shownText;
        NextDialog<RecoveryDialog> answer([&](RecoveryDialog* dialog) {
            QCOMPARE(dialog->windowTitle(), QString("Recover Scene"));
            QCOMPARE(dialog->recoverButton()->text(), QString("Recover"));
            QCOMPARE(dialog->discardButton()->text(), QString("Discard"));
            QCOMPARE(dialog->laterButton()->text(), QString("Later"));
            shownText = dialog->informativeText();
            dialog->recoverButton()->click();
        });
        QVERIFY(window.offerRecovery());
        QVERIFY(answer.shown);
        QVERIFY2(shownText.contains("Recovery test"), qPrintable(shownText));
        QVERIFY2(shownText.contains(QLocale().toString(last->written.toLocalTime(),
                                                       QLocale::LongFormat)),
                 qPrintable(shownText));
        QVERIFY2(shownText.contains(QString::number(last->time, 'f', 3) + " s"),
                 qPrintable(shownText));

        EditorDocument& doc = window.document();
        QCOMPARE(doc.filePath(), QFileInfo(scenePath_).absoluteFilePath());  // Save goes there
        QVERIFY(doc.isModified());
        // The simulation is taken again to the time it had.
        if (BakeJob* bake = window.recoveryBake()) {
            test::ReceivedSignals<bool, QString> finished(bake, &BakeJob::finished);
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
            QVERIFY2(std::get<0>(finished.emissions[0]),
                     qPrintable(std::get<1>(finished.emissions[0])));
        }
        doc.controller().locked([&] {
            const Scene& scene = doc.scene();
            QCOMPARE(scene.find("gravity")->params().getVec3("g"), Vec3d(0, -4.5, 0));
            QCOMPARE(scene.find("springs")->params().getReal("stiffness_scale"), 1.5);
            QVERIFY(scene.find("pins")->params().getIntList("vertices") == IntList{5});
            QCOMPARE(scene.find("pins")->params().getString("select"), std::string("top_corners"));
            const Simulation& simulation = doc.controller().simulation();
            QVERIFY2(sameBits(simulation.time(), last->time),
                     qPrintable(QString("%1 / %2")
                                    .arg(simulation.time(), 0, 'g', 17)
                                    .arg(last->time, 0, 'g', 17)));
            QCOMPARE(simulation.steps(), last->steps);
            // The pins of the scene and the one added.
            for (Index v : {0, 7, 5}) QVERIFY(simulation.cloth().isPinned(v));
            QVERIFY(!simulation.cloth().isPinned(6));
        });
        // The child's file is gone; this window's own holds the scene now.
        QVERIFY(!QFile::exists(orphanPath));
        QCOMPARE(recoveryFiles(folder_),
                 QStringList{QFileInfo(window.autosave().recoveryPath()).fileName()});

        // Saving writes the scene's own file, which is then as recovered.
        QVERIFY(window.saveFile(true));
        QVERIFY(!doc.isModified());
        const Scene saved = loadScene(scenePath_.toStdString(), test::plugins());
        QCOMPARE(saved.find("gravity")->params().getVec3("g"), Vec3d(0, -4.5, 0));
        QFile scene(scenePath_);
        QVERIFY(scene.open(QIODevice::WriteOnly | QIODevice::Truncate));
        scene.write(kScene);  // back as it was, for the tests that follow
    }

    void discardDeletesLaterKeeps() {
        const QString path = placeOrphan("31-00000001", sampleRecord());
        MainWindow window(test::plugins());
        QVERIFY(window.newScene(true));
        {
            NextDialog<RecoveryDialog> later([](RecoveryDialog* d) { d->laterButton()->click(); });
            QVERIFY(!window.offerRecovery());
            QVERIFY(later.shown);
        }
        QVERIFY(QFile::exists(path));
        QCOMPARE(window.document().displayName(), QString("Untitled"));
        QVERIFY(!window.document().isModified());
        {
            // Esc is Later too.
            NextDialog<RecoveryDialog> escape([](RecoveryDialog* d) { d->reject(); });
            QVERIFY(!window.offerRecovery());
            QVERIFY(escape.shown);
        }
        QVERIFY(QFile::exists(path));
        {
            NextDialog<RecoveryDialog> discard([](RecoveryDialog* d) {
                d->discardButton()->click();
            });
            QVERIFY(!window.offerRecovery());
            QVERIFY(discard.shown);
        }
        QVERIFY(!QFile::exists(path));
        QVERIFY(!QFile::exists(QDir(folder_).filePath("31-00000001.lock")));
        QCOMPARE(window.document().displayName(), QString("Untitled"));
        // Nothing more to offer: no dialog.
        NextDialog<RecoveryDialog> none([](RecoveryDialog* d) { d->laterButton()->click(); });
        QVERIFY(!window.offerRecovery());
        QVERIFY(!none.shown);
    }

    void aFileThatDoesNotLoadChangesNothing() {
        MainWindow window(test::plugins());
        QString error;
        QVERIFY(window.openFile(scenePath_, true));
        const QString unreadable = QDir(folder_).filePath("32-00000002.json");
        QDir().mkpath(folder_);
        QFile file(unreadable);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{\"weft_recovery\": 1, \"scene\": ");
        file.close();
        RecoveryRecord broken = sampleRecord();
        broken.sceneYaml = "weft: 1\ncloth: [\n";
        broken.written = broken.written.addSecs(-60);  // the older of the two
        const QString badScene = placeOrphan("33-00000003", broken);
        // Newest first: the unreadable file, then the scene that does not load.
        const auto writtenSecondsAgo = [](const QString& path, int seconds) {
            QFile f(path);
            return f.open(QIODevice::ReadWrite) &&
                   f.setFileTime(QDateTime::currentDateTime().addSecs(-seconds),
                                 QFileDevice::FileModificationTime);
        };
        QVERIFY(writtenSecondsAgo(unreadable, 10));
        QVERIFY(writtenSecondsAgo(badScene, 20));

        const std::string before = window.document().controller().locked([&] {
            return sceneToYaml(window.document().scene());
        });
        // The dialog says the file cannot be read; Recover says it again, and it stays.
        QString shown, said;
        std::unique_ptr<NextDialog<QMessageBox>> message;
        NextDialog<RecoveryDialog> recover([&](RecoveryDialog* d) {
            shown = d->informativeText();
            message = std::make_unique<NextDialog<QMessageBox>>([&](QMessageBox* box) {
                said = box->text() + "\n" + box->informativeText();
                box->accept();
            });
            d->recoverButton()->click();
        });
        QVERIFY(!window.offerRecovery());
        QVERIFY(message && message->shown);
        QVERIFY2(shown.contains("not a recovery file"), qPrintable(shown));
        QVERIFY2(said.contains("Cannot recover the scene"), qPrintable(said));
        QVERIFY2(said.contains("32-00000002.json stays"), qPrintable(said));
        QVERIFY(QFile::exists(unreadable));
        // Quiet, after the first is discarded: the scene that does not load.
        QFile::remove(unreadable);
        QVERIFY(!window.offerRecovery(RecoveryChoice::Recover, true));
        QVERIFY(QFile::exists(badScene));
        EditorDocument& doc = window.document();
        QCOMPARE(doc.filePath(), QFileInfo(scenePath_).absoluteFilePath());
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.controller().locked([&] { return sceneToYaml(doc.scene()); }), before);
    }

    void aRunningEditorsRecoveryIsNotOffered() {
        ChildEditor other({scenePath_, "--autosave-interval", "0.2", "--paused", "--pin", "3"});
        QVERIFY2(other.start() > 0, "the editor did not start (is xvfb-run installed?)");
        const auto record = waitForRecovery(folder_, other.pid(), [&](const RecoveryRecord& r) {
            const Scene scene = parseScene(r.sceneYaml, scenePath_.toStdString(), test::plugins());
            return scene.find("pins")->params().getIntList("vertices") == IntList{3};
        });
        QVERIFY2(record, "the other editor wrote no recovery file with its pin");
        const QStringList othersFiles = recoveryFiles(folder_);
        QCOMPARE(othersFiles.size(), 1);
        {
            MainWindow window(test::plugins());
            QVERIFY(window.openFile(scenePath_, true));
            NextDialog<RecoveryDialog> none([](RecoveryDialog* d) { d->laterButton()->click(); });
            QVERIFY(!window.offerRecovery());
            QVERIFY(!none.shown);
            QVERIFY(window.offerRecovery(RecoveryChoice::Discard, true) == false);
            QTRY_COMPARE(recoveryFiles(folder_).size(), 2);  // the other's and this window's
            // A clean exit, through the usual question: this window's file goes, the other's
            // stays.
            QVERIFY(applyPin(window.document(), "4", nullptr));
            NextDialog<QMessageBox> dontSave([](QMessageBox* box) {
                QCOMPARE(box->windowTitle(), QString("Unsaved changes"));
                box->button(QMessageBox::Discard)->click();
            });
            QVERIFY(window.close());
            QVERIFY(dontSave.shown);
            QCOMPARE(recoveryFiles(folder_), othersFiles);
        }
        QCOMPARE(recoveryFiles(folder_), othersFiles);
        // Once it is gone, its file is offered.
        QVERIFY(other.killHard());
        std::vector<OrphanedRecovery> orphans = findOrphanedRecoveries(folder_);
        QCOMPARE(orphans.size(), std::size_t(1));
        QCOMPARE(QFileInfo(orphans.front().path()).fileName(), othersFiles.front());
    }

    // weft-editor --recovery answers without the dialog: discard, then recover.
    void theCommandLineAnswersTheDialog() {
        const QString discarded = placeOrphan("34-00000004", sampleRecord());
        {
            ChildEditor child({scenePath_, "--recovery", "discard", "--autosave-interval", "0.2"});
            QVERIFY2(child.start() > 0, "the editor did not start (is xvfb-run installed?)");
            // Discarded, and the editor opened the scene of its command line.
            const auto own = waitForRecovery(folder_, child.pid(), [&](const RecoveryRecord& r) {
                return r.filePath == QFileInfo(scenePath_).absoluteFilePath();
            });
            QVERIFY(own);
            QVERIFY(!QFile::exists(discarded));
            QVERIFY(child.killHard());
        }
        clearFolder();

        RecoveryRecord record = sampleRecord();
        record.filePath = record.baseFile = QFileInfo(scenePath_).absoluteFilePath();
        Scene scene = parseScene(kScene, scenePath_.toStdString(), test::plugins());
        scene.find("gravity")->params().set("g", Vec3d(0, -2, 0));
        record.sceneYaml = sceneToYaml(scene);
        record.time = 0.1;
        const QString recovered = placeOrphan("35-00000005", record);
        ChildEditor child({"--recovery", "recover", "--autosave-interval", "0.2"});
        QVERIFY2(child.start() > 0, "the editor did not start (is xvfb-run installed?)");
        // Its own file holds the recovered scene, simulated again to 0.1 s (50 steps).
        const auto own = waitForRecovery(folder_, child.pid(),
                                         [](const RecoveryRecord& r) { return r.steps == 50; });
        QVERIFY2(own, "the editor's own file never reached the recovered time");
        QVERIFY(!QFile::exists(recovered));
        QCOMPARE(own->filePath, record.filePath);
        QVERIFY(std::abs(own->time - 0.1) < 1e-12);
        const Scene written = parseScene(own->sceneYaml, scenePath_.toStdString(), test::plugins());
        QCOMPARE(written.find("gravity")->params().getVec3("g"), Vec3d(0, -2, 0));
        // And it stays there, paused: no step after the bake.
        QTest::qWait(600);
        const auto later =
            readRecoveryFile(QDir(folder_).filePath(recoveryFiles(folder_).front()), nullptr);
        QVERIFY(later);
        QCOMPARE(later->steps, std::int64_t(50));
        QVERIFY(child.killHard());
    }

    void aCancelledCloseKeepsTheFile() {
        MainWindow window(test::plugins());
        QVERIFY(window.openFile(scenePath_, true));
        QVERIFY(applyPin(window.document(), "4", nullptr));
        QTRY_COMPARE(recoveryFiles(folder_).size(), 1);
        {
            NextDialog<QMessageBox> cancel([](QMessageBox* box) {
                box->button(QMessageBox::Cancel)->click();
            });
            QVERIFY(!window.close());
            QVERIFY(cancel.shown);
        }
        QCOMPARE(recoveryFiles(folder_).size(), 1);
        NextDialog<QMessageBox> dontSave([](QMessageBox* box) {
            box->button(QMessageBox::Discard)->click();
        });
        QVERIFY(window.close());
        QVERIFY(recoveryFiles(folder_).isEmpty());
    }
};

QTEST_MAIN(TestRecovery)
#include "test_recovery.moc"
