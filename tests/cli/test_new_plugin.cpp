// `weft new-plugin`: what it refuses (a name that is not a lower-case C identifier or is
// reserved, a kind it does not know, a type that a loaded plugin has, a target that exists
// and is not an empty folder), each with exit code 2, a message that says why and nothing
// written; and what it writes for each kind. Building and running what it writes against an
// installed Weft is tests/sdk/test_sdk.cpp.

#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>

namespace {

// Runs this build's weft in `folder` (new-plugin writes into the current folder by default).
weft::test::CliResult runIn(const QString& folder, const QStringList& arguments) {
    QProcess process;
    process.setWorkingDirectory(folder);
    process.start(QString::fromUtf8(WEFT_CLI_PATH), arguments);
    weft::test::CliResult result;
    if (!process.waitForFinished(60000)) {
        process.kill();
        process.waitForFinished();
        result.err = "timed out";
        return result;
    }
    result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

// Every file below `folder`, relative to it, sorted.
QStringList filesBelow(const QString& folder) {
    QStringList files;
    QDir root(folder);
    std::function<void(const QString&)> walk = [&](const QString& path) {
        const QDir dir(path);
        for (const QFileInfo& entry :
             dir.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot)) {
            if (entry.isDir())
                walk(entry.filePath());
            else
                files << root.relativeFilePath(entry.filePath());
        }
    };
    walk(folder);
    files.sort();
    return files;
}

QString read(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

}  // namespace

class TestNewPlugin : public QObject {
    Q_OBJECT
private slots:
    void refusesNamesThatAreNotLowerCaseIdentifiers_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("why");
        QTest::newRow("capital") << "Demo"
                                 << "not a valid plugin name";
        QTest::newRow("leading digit") << "1demo"
                                       << "not a valid plugin name";
        QTest::newRow("leading underscore") << "_demo"
                                            << "not a valid plugin name";
        QTest::newRow("dash") << "my-plugin"
                              << "not a valid plugin name";
        QTest::newRow("dot") << "my.plugin"
                             << "not a valid plugin name";
        QTest::newRow("path") << "a/b"
                              << "not a valid plugin name";
        QTest::newRow("too long") << QString(65, 'a') << "not a valid plugin name";
        QTest::newRow("empty") << ""
                               << "the name is empty";
        QTest::newRow("keyword") << "int"
                                 << "reserved";
        QTest::newRow("cmake target") << "test"
                                      << "reserved";
    }
    void refusesNamesThatAreNotLowerCaseIdentifiers() {
        QFETCH(QString, name);
        QFETCH(QString, why);
        QTemporaryDir dir;
        const auto r = runIn(dir.path(), {"new-plugin", name, "--kind", "force"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(why), qPrintable(r.err));
        QVERIFY2(r.err.contains("lower-case C identifier"), qPrintable(r.err));
        QVERIFY(filesBelow(dir.path()).isEmpty());
        QVERIFY(QDir(dir.path()).isEmpty());
    }

    void refusesAnUnknownOrMissingKind() {
        QTemporaryDir dir;
        auto r = runIn(dir.path(), {"new-plugin", "demo", "--kind", "solver"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("unknown kind 'solver'"), qPrintable(r.err));
        QVERIFY2(r.err.contains("force, integrator, collider or constraint"), qPrintable(r.err));
        r = runIn(dir.path(), {"new-plugin", "demo"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--kind is required"), qPrintable(r.err));
        r = runIn(dir.path(), {"new-plugin", "--kind", "force"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("usage: weft new-plugin NAME"), qPrintable(r.err));
        r = runIn(dir.path(), {"new-plugin", "demo", "--kind", "force", "a", "b"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(QDir(dir.path()).isEmpty());
    }

    // A type the standard plugins provide would be refused as a duplicate at load time.
    void refusesTheNameOfALoadedType() {
        QTemporaryDir dir;
        const auto r = runIn(dir.path(), {"new-plugin", "gravity", "--kind", "force"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("'gravity' is already a component type"), qPrintable(r.err));
        QVERIFY2(r.err.contains("weft_gravity.so"), qPrintable(r.err));
        QVERIFY(QDir(dir.path()).isEmpty());
    }

    // Never over anything: a folder with a file in it keeps exactly that file, unchanged;
    // a file of the plugin's name is not replaced by a folder.
    void neverWritesIntoAnExistingFolderOrFile() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("demo"));
        {
            QFile keep(dir.filePath("demo/CMakeLists.txt"));
            QVERIFY(keep.open(QIODevice::WriteOnly));
            keep.write("# mine\n");
        }
        auto r = runIn(dir.path(), {"new-plugin", "demo", "--kind", "force"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("already exists and is not empty"), qPrintable(r.err));
        QVERIFY2(r.err.contains("nothing was written"), qPrintable(r.err));
        QCOMPARE(filesBelow(dir.filePath("demo")), QStringList{"CMakeLists.txt"});
        QCOMPARE(read(dir.filePath("demo/CMakeLists.txt")), QString("# mine\n"));

        {
            QFile file(dir.filePath("other"));
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("x");
        }
        r = runIn(dir.path(), {"new-plugin", "other", "--kind", "collider"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("exists and is not a folder"), qPrintable(r.err));
        QCOMPARE(read(dir.filePath("other")), QString("x"));
    }

    // Each kind: the five files, a CMake project on find_package(Weft) + weft_add_plugin
    // with a test registered with CTest, a component deriving from the kind's interface,
    // the WEFT_PLUGIN registration of the type `demo`; then a second run into the same
    // folder is refused. DIR given (created as needed), or the current folder.
    void writesAProjectForEachKind_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("base");
        QTest::addColumn<QString>("method");
        QTest::newRow("force") << "force"
                               << "public weft::Force"
                               << "addForces";
        QTest::newRow("integrator") << "integrator"
                                    << "public weft::Integrator"
                                    << "step";
        QTest::newRow("collider") << "collider"
                                  << "public weft::Collider"
                                  << "resolve";
        QTest::newRow("constraint") << "constraint"
                                    << "public weft::Constraint"
                                    << "project";
    }
    void writesAProjectForEachKind() {
        QFETCH(QString, kind);
        QFETCH(QString, base);
        QFETCH(QString, method);
        QTemporaryDir dir;
        const auto r = runIn(dir.path(), {"new-plugin", "demo", "--kind", kind, "plugins/mine"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QString root = dir.filePath("plugins/mine/demo");
        const QStringList expected = {"CMakeLists.txt", "Demo.cpp", "Demo.h", "Plugin.cpp",
                                      "tests/test_demo.cpp"};
        QCOMPARE(filesBelow(root), expected);
        for (const QString& file : expected) QVERIFY2(r.out.contains(file), qPrintable(r.out));
        QVERIFY2(r.out.contains("-DCMAKE_PREFIX_PATH="), qPrintable(r.out));

        const QString cmake = read(root + "/CMakeLists.txt");
        QVERIFY(cmake.contains("find_package(Weft REQUIRED)"));
        QVERIFY(cmake.contains("weft_add_plugin(demo Demo.cpp Plugin.cpp)"));
        QVERIFY(cmake.contains("enable_testing()"));
        QVERIFY(cmake.contains("add_test(NAME demo COMMAND test_demo)"));
        QVERIFY(!cmake.contains("{{"));
        const QString header = read(root + "/Demo.h");
        QVERIFY2(header.contains("class Demo final : " + base), qPrintable(header));
        QVERIFY(read(root + "/Demo.cpp").contains("Demo::" + method + "("));
        const QString plugin = read(root + "/Plugin.cpp");
        QVERIFY(plugin.contains("registrar.add<demo_plugin::Demo>(\"demo\""));
        QVERIFY(plugin.contains("WEFT_PLUGIN(\"demo\""));
        const QString test = read(root + "/tests/test_demo.cpp");
        QVERIFY(test.contains("QTEST_GUILESS_MAIN(TestDemo)"));
        QVERIFY(test.contains("#include \"test_demo.moc\""));
        for (const QString& file : expected)
            QVERIFY2(!read(root + "/" + file).contains("{{"), qPrintable(file));

        const auto again =
            runIn(dir.path(), {"new-plugin", "demo", "--kind", kind, "plugins/mine"});
        QCOMPARE(again.exitCode, 2);
        QCOMPARE(filesBelow(root), expected);
    }

    void writesIntoTheCurrentFolderOrAnEmptyOne() {
        QTemporaryDir dir;
        auto r = runIn(dir.path(), {"new-plugin", "my_floor", "--kind", "collider"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(dir.filePath("my_floor/MyFloor.h")));
        QVERIFY(read(dir.filePath("my_floor/CMakeLists.txt"))
                    .contains("weft_add_plugin(my_floor MyFloor.cpp Plugin.cpp)"));
        QVERIFY(QDir(dir.path()).mkpath("empty/limit"));
        r = runIn(dir.path(), {"new-plugin", "limit", "--kind", "constraint", "empty"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(dir.filePath("empty/limit/tests/test_limit.cpp")));
    }
};

QTEST_GUILESS_MAIN(TestNewPlugin)
#include "test_new_plugin.moc"
