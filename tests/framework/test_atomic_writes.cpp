// Nothing lost: every writer (scene save, OBJ export, the raw atomic write, and `weft run`'s
// stats CSV and exported frames) writes a temporary file beside the target and renames it.
// Shown for real, in a child process: with a file size limit (RLIMIT_FSIZE, a full disk:
// the write fails with EFBIG part way through), and as an unprivileged user in a read-only
// folder (the suite runs as root, whom permission bits do not bind). Each time the write is
// reported, the old file stays whole and no temporary file is left behind.

#include "ChildProcess.h"
#include "TestComponents.h"
#include "TestSupport.h"

#include <weft/AtomicFile.h>
#include <weft/ClothBuilder.h>
#include <weft/ObjWriter.h>
#include <weft/SceneIO.h>

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

using namespace weft;

namespace {

enum class Writer { SceneSave, ObjExport, AtomicWrite, StatsCsv, Frames };

const char* kOldContent = "the old file, which must survive\n";

// Every test writes at least this much, and the full disk allows this little: the write
// fails part way, after the limit's worth of bytes went to the temporary file.
constexpr std::uint64_t kLimit = 16 * 1024;
constexpr std::size_t kAtLeast = 64 * 1024;

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeFile(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

std::vector<std::string> entries(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& item : std::filesystem::directory_iterator(folder))
        names.push_back(item.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

int openDescriptors() {
    return int(std::distance(std::filesystem::directory_iterator("/proc/self/fd"),
                             std::filesystem::directory_iterator()));
}

// A scene whose saved text is long: one mass per vertex of a 100 x 100 grid.
Scene largeScene(const Registry& registry) {
    Scene scene = loadScene(test::dataPath("scenes/format_example.yaml"), registry);
    scene.cloth.grid->rows = 100;
    scene.cloth.grid->cols = 100;
    scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
    scene.cloth.mass.perVertex.clear();
    for (int k = 0; k < 10000; ++k) scene.cloth.mass.perVertex.push_back(0.001 + 1e-7 * k);
    return scene;
}

// A 64 x 64 grid: its OBJ text holds 4096 v, vt and vn lines and 7938 faces.
Cloth largeCloth() {
    GridSpec grid;
    grid.rows = grid.cols = 64;
    return buildGridGeometry(grid);
}

const Registry& registry() {
    static const std::unique_ptr<Registry> instance = [] {
        auto r = std::make_unique<Registry>();
        test::addTestComponents(*r);
        test::addStandardStandIns(*r);
        return r;
    }();
    return *instance;
}

// One place to write to, prepared with an old file in it.
struct Target {
    QTemporaryDir root;
    std::filesystem::path folder;  // where the target lives
    std::filesystem::path file;    // the target, holding kOldContent
    std::filesystem::path scene;   // for the command line writers: a 40 x 40 curtain

    explicit Target(Writer writer) {
        // Readable by the unprivileged child: QTemporaryDir makes its folder 0700.
        ::chmod(root.path().toLocal8Bit().constData(), 0755);
        const std::filesystem::path base = root.path().toStdString();
        folder = base / "out";
        std::filesystem::create_directory(folder);
        const char* names[] = {"scene.yaml", "cloth.obj", "data.txt", "stats.csv",
                               "frame_00000.obj"};
        file = folder / names[int(writer)];
        writeFile(file, kOldContent);
        scene = base / "curtain.yaml";
        writeFile(scene,
                  "weft: 1\ncloth: {grid: {rows: 40, cols: 40, width: 1, height: 1}, mass: 16}\n"
                  "integrator: {type: semi_implicit_euler, dt: 0.0005}\n"
                  "forces:\n  - {type: springs}\n  - {type: gravity}\n"
                  "constraints:\n  - {type: pins, vertices: [0, 39]}\n");
    }
};

bool isCommandLine(Writer writer) { return writer == Writer::StatsCsv || writer == Writer::Frames; }

QStringList commandLine(const Target& target, Writer writer) {
    QStringList args{"run", QString::fromStdString(target.scene.string()), "--quiet"};
    if (writer == Writer::StatsCsv)
        args << "--steps"
             << "1000"
             << "--every"
             << "1"
             << "--stats" << QString::fromStdString(target.file.string());
    else
        args << "--steps"
             << "1"
             << "--export" << QString::fromStdString(target.folder.string());
    return args;
}

// In-process writers: the text they write, and the write itself.
std::string contentOf(Writer writer) {
    switch (writer) {
    case Writer::SceneSave: return sceneToYaml(largeScene(registry()));
    case Writer::ObjExport: return clothToObj(largeCloth(), "a large cloth");
    case Writer::AtomicWrite: return std::string(kAtLeast, 'x');
    default: return {};
    }
}

void write(Writer writer, const std::filesystem::path& file) {
    switch (writer) {
    case Writer::SceneSave: saveScene(largeScene(registry()), file); break;
    case Writer::ObjExport: writeObj(file, largeCloth(), "a large cloth"); break;
    case Writer::AtomicWrite: writeFileAtomically(file, std::string(kAtLeast, 'x')); break;
    default: break;
    }
}

// In the child: the write must throw a std::runtime_error naming the file and the reason,
// and leave no descriptor open. Empty when it did.
std::string expectFailedWrite(Writer writer, const std::filesystem::path& file,
                              const std::string& reason) {
    const int before = openDescriptors();
    for (int attempt = 0; attempt < 3; ++attempt) {
        try {
            write(writer, file);
            return "the write succeeded";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            if (what.find(file.string()) == std::string::npos ||
                what.find(reason) == std::string::npos)
                return "unclear message: " + what;
        }
    }
    const int after = openDescriptors();
    if (after != before)
        return "descriptors leaked: " + std::to_string(before) + " before, " +
               std::to_string(after) + " after";
    return {};
}

void addWriterRows() {
    QTest::addColumn<int>("writer");
    QTest::newRow("scene save") << int(Writer::SceneSave);
    QTest::newRow("OBJ export") << int(Writer::ObjExport);
    QTest::newRow("writeFileAtomically") << int(Writer::AtomicWrite);
    QTest::newRow("weft run --stats") << int(Writer::StatsCsv);
    QTest::newRow("weft run --export") << int(Writer::Frames);
}

}  // namespace

class TestAtomicWrites : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // The control: without limits each writer replaces the old file whole (no tail of it
    // left), as an ordinary 0644 file, and leaves nothing else in the folder.
    void aWriteReplacesTheOldFileWhole_data() { addWriterRows(); }
    void aWriteReplacesTheOldFileWhole() {
        QFETCH(int, writer);
        const Writer w = Writer(writer);
        Target target(w);
        if (isCommandLine(w)) {
            const auto r = test::runCli(commandLine(target, w));
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            const std::string text = readFile(target.file);
            if (w == Writer::StatsCsv) {
                // The header and one row per step, 0 to 1000.
                QCOMPARE(std::count(text.begin(), text.end(), '\n'), std::ptrdiff_t(1 + 1001));
                QVERIFY(text.rfind("frame,step,time", 0) == 0);
            } else {
                // 1600 particles, 2 x 39 x 39 triangles.
                QCOMPARE(QString::fromStdString(text).count(
                             QRegularExpression("^v ", QRegularExpression::MultilineOption)),
                         1600);
                QCOMPARE(QString::fromStdString(text).count(
                             QRegularExpression("^f ", QRegularExpression::MultilineOption)),
                         3042);
            }
            QVERIFY(text.size() >= kAtLeast);
        } else {
            write(w, target.file);
            const std::string expected = contentOf(w);
            QVERIFY(expected.size() >= kAtLeast);
            QVERIFY(readFile(target.file) == expected);
        }
        struct stat info {};
        QCOMPARE(::stat(target.file.c_str(), &info), 0);
        QCOMPARE(int(info.st_mode & 0777), 0644);
        // (One step at the default 30 frames per second exports the initial frame only.)
        QCOMPARE(entries(target.folder), std::vector<std::string>{target.file.filename().string()});
    }

    // A full disk, for real: a 16 KiB file size limit in the child, and at least 64 KiB to
    // write. The write fails with EFBIG ("File too large") part way through the temporary.
    void aFullDiskKeepsTheOldFileWhole_data() { addWriterRows(); }
    void aFullDiskKeepsTheOldFileWhole() {
        QFETCH(int, writer);
        const Writer w = Writer(writer);
        Target target(w);
        test::ChildLimits limits;
        limits.fileSizeLimit = kLimit;
        if (isCommandLine(w)) {
            const auto r = test::runCliInChild(commandLine(target, w), limits);
            QVERIFY2(r.exitCode == 2, qPrintable(QString::number(r.exitCode) + ": " + r.err));
            QVERIFY2(r.err.contains(QString::fromStdString("cannot write " +
                                                           target.file.string())) &&
                         r.err.contains("File too large"),
                     qPrintable(r.err));
        } else {
            QVERIFY(contentOf(w).size() >= kAtLeast);
            const auto child = test::runInChild(limits, [&] {
                return expectFailedWrite(w, target.file, "File too large");
            });
            QVERIFY2(child.exited && child.report.empty(), child.report.c_str());
        }
        QCOMPARE(readFile(target.file), std::string(kOldContent));
        QCOMPARE(entries(target.folder), std::vector<std::string>{target.file.filename().string()});
    }

    // A read-only folder, for real: the child drops to uid 65534 when the suite runs as root
    // (the folder belongs to root), and the folder is 0555 either way.
    void aReadOnlyFolderKeepsTheOldFileWhole_data() { addWriterRows(); }
    void aReadOnlyFolderKeepsTheOldFileWhole() {
        QFETCH(int, writer);
        const Writer w = Writer(writer);
        Target target(w);
        QCOMPARE(::chmod(target.folder.c_str(), 0555), 0);
        test::ChildLimits limits;
        limits.unprivileged = true;
        if (isCommandLine(w)) {
            const auto r = test::runCliInChild(commandLine(target, w), limits);
            QVERIFY2(r.exitCode == 2, qPrintable(QString::number(r.exitCode) + ": " + r.err));
            QVERIFY2(r.err.contains(QString::fromStdString("cannot write " +
                                                           target.file.string())) &&
                         r.err.contains("Permission denied"),
                     qPrintable(r.err));
        } else {
            const auto child = test::runInChild(limits, [&] {
                return expectFailedWrite(w, target.file, "Permission denied");
            });
            QVERIFY2(child.exited && child.report.empty(), child.report.c_str());
        }
        ::chmod(target.folder.c_str(), 0755);
        QCOMPARE(readFile(target.file), std::string(kOldContent));
        QCOMPARE(entries(target.folder), std::vector<std::string>{target.file.filename().string()});
    }
};

QTEST_GUILESS_MAIN(TestAtomicWrites)
#include "test_atomic_writes.moc"
