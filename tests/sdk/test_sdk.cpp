// The SDK end to end, as a plugin author uses it, in a fresh prefix:
//  - `cmake --install` of this build tree gives the layout of an installed Weft (libweft, its
//    headers, the CMake package, the standard plugins, weft, weft-editor, the scenes and the
//    tutorial's source), with binaries that find libweft and the plugins relative to
//    themselves ($ORIGIN run paths, no path into the build tree);
//  - the installed weft lists the standard plugins with no environment variable, and finds
//    the bench presets;
//  - the tutorial plugin, copied by the install, configures with find_package(Weft) from
//    that prefix alone, builds, and passes its own tests with ctest; the installed weft
//    loads it with --plugin-dir and WEFT_PLUGIN_PATH, runs its scene, names both files of a
//    type clash, and finds it with no option once `cmake --install` put it in the prefix;
//  - `weft new-plugin demo --kind K` writes, for each of the four kinds, a project that
//    builds against the prefix and whose test passes, and whose plugin the installed weft
//    loads with the type of that kind;
//  - plugins with an author's mistakes (tests/sdk/faulty) get messages that say what and
//    where: another compiler is warned about at configure time, a build key of another Weft
//    version shows both keys, a throwing constructor and a throwing step name the component
//    (and, for the constructor, the plugin file).
// One configure and one build (-j2) per project.

#include "TestSupport.h"

#include <weft/PluginApi.h>
#include <weft/Version.h>

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Result {
    int exitCode = -1;
    QString out;
    QString err;
    double seconds = 0;
};

QString lastLines(const QString& text, int count = 60) {
    const QStringList lines = text.split('\n');
    return lines.mid(std::max<qsizetype>(0, lines.size() - count)).join('\n');
}

QByteArray describe(const QString& what, const Result& r) {
    return (what + ": exit " + QString::number(r.exitCode) + "\n--- stdout\n" + lastLines(r.out) +
            "\n--- stderr\n" + lastLines(r.err))
        .toUtf8();
}

// A value of this build's CMakeCache.txt, or an empty string.
QString cacheValue(const QString& key) {
    QFile cache(QString::fromUtf8(WEFT_BINARY_DIR) + "/CMakeCache.txt");
    if (!cache.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
    const QRegularExpression line("^" + QRegularExpression::escape(key) + ":[A-Z]+=(.*)$");
    while (!cache.atEnd()) {
        const auto match = line.match(QString::fromUtf8(cache.readLine()).trimmed());
        if (match.hasMatch()) return match.captured(1);
    }
    return {};
}

QString canonical(const QString& path) { return QFileInfo(path).canonicalFilePath(); }

QJsonObject parseJson(const QString& text) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
    return error.error == QJsonParseError::NoError ? doc.object() : QJsonObject();
}

// type -> kind, over `weft plugins --json` components.
QMap<QString, QString> componentKinds(const QJsonObject& listing) {
    QMap<QString, QString> kinds;
    for (const auto& c : listing["components"].toArray())
        kinds[c.toObject()["type"].toString()] = c.toObject()["kind"].toString();
    return kinds;
}

const QJsonObject componentOf(const QJsonObject& listing, const QString& type) {
    for (const auto& c : listing["components"].toArray())
        if (c.toObject()["type"].toString() == type) return c.toObject();
    return {};
}

}  // namespace

class TestSdk : public QObject {
    Q_OBJECT
    QTemporaryDir work_;
    QString prefix_;
    QString cmake_, ctest_, compiler_, launcher_;
    QStringList sanitizerFlags_;  // for the projects built against a sanitized Weft
    QString tutorialBuild_;
    bool installed_ = false;
    bool tutorialBuilt_ = false;
    QElapsedTimer clock_;

    // The environment of an author's shell: nothing that points at this build tree. For the
    // speed of the next run, ccache sees the paths relative to the work folder, whose name
    // changes every run, and leaves out of its hash the folders that Qt6::Test defines for
    // QFINDTESTDATA, which no test here uses: the objects of one run then serve the next.
    QProcessEnvironment environment() const {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* name :
             {"WEFT_PLUGIN_PATH", "LD_LIBRARY_PATH", "CMAKE_PREFIX_PATH", "Weft_DIR"})
            env.remove(name);
        env.insert("CCACHE_BASEDIR", work_.path());
        env.insert("CCACHE_IGNOREOPTIONS", "-DQT_TESTCASE_BUILDDIR=* -DQT_TESTCASE_SOURCEDIR=*");
        return env;
    }

    Result run(const QString& program, const QStringList& arguments, const QProcessEnvironment& env,
               int timeoutMs = 300000) const {
        QElapsedTimer timer;
        timer.start();
        QProcess process;
        process.setProcessEnvironment(env);
        process.setWorkingDirectory(work_.path());
        process.start(program, arguments);
        Result result;
        if (!process.waitForFinished(timeoutMs)) {
            process.kill();
            process.waitForFinished();
            result.err = program + " did not finish in " + QString::number(timeoutMs / 1000) + " s";
            return result;
        }
        result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
        result.out = QString::fromUtf8(process.readAllStandardOutput());
        result.err = QString::fromUtf8(process.readAllStandardError());
        result.seconds = timer.elapsed() / 1000.0;
        return result;
    }
    Result run(const QString& program, const QStringList& arguments) const {
        return run(program, arguments, environment());
    }
    Result weft(const QStringList& arguments) const {
        return run(prefix_ + "/bin/weft", arguments);
    }

    // Configures `source` into `build` against the prefix alone and builds it; an empty
    // string when both worked, otherwise what failed.
    QByteArray configureAndBuild(const QString& source, const QString& build,
                                 const char* what) const {
        QStringList configure = {"-S",
                                 source,
                                 "-B",
                                 build,
                                 "-G",
                                 "Ninja",
                                 "-DCMAKE_BUILD_TYPE=Release",
                                 "-DCMAKE_PREFIX_PATH=" + prefix_,
                                 "-DCMAKE_CXX_COMPILER=" + compiler_};
        if (!launcher_.isEmpty()) configure << "-DCMAKE_CXX_COMPILER_LAUNCHER=" + launcher_;
        configure << sanitizerFlags_;
        const Result configured = run(cmake_, configure);
        if (configured.exitCode != 0) return describe(QString("configuring ") + what, configured);
        // The same compiler as Weft's, a package found as documented: nothing to warn about.
        if (configured.err.contains("CMake Warning"))
            return describe(QString("configuring ") + what + " warned", configured);
        const Result built = run(cmake_, {"--build", build, "-j", "2"});
        if (built.exitCode != 0) return describe(QString("building ") + what, built);
        qInfo("%s: configured in %.1f s, built in %.1f s", what, configured.seconds, built.seconds);
        return {};
    }

    QByteArray runTests(const QString& build, const char* what, QString* output = nullptr) const {
        const Result tested = run(ctest_, {"--test-dir", build, "--output-on-failure"});
        if (output) *output = tested.out;
        if (tested.exitCode != 0 || !tested.out.contains("100% tests passed"))
            return describe(QString("testing ") + what, tested);
        qInfo("%s: tests passed in %.1f s", what, tested.seconds);
        return {};
    }

private slots:
    void initTestCase() {
        clock_.start();
        QVERIFY(work_.isValid());
        prefix_ = work_.filePath("prefix");
        cmake_ = QStandardPaths::findExecutable("cmake");
        QVERIFY2(!cmake_.isEmpty(), "cmake is needed to install and to build plugins");
        ctest_ = QFileInfo(cmake_).dir().filePath("ctest");
        if (!QFileInfo(ctest_).isExecutable()) ctest_ = QStandardPaths::findExecutable("ctest");
        QVERIFY2(!ctest_.isEmpty(), "ctest is needed to run the plugins' tests");
        QVERIFY2(!QStandardPaths::findExecutable("ninja").isEmpty(), "ninja is needed");
        // The compiler of this build: another one would give plugins another build key.
        compiler_ = cacheValue("CMAKE_CXX_COMPILER");
        QVERIFY2(!compiler_.isEmpty(), "no CMAKE_CXX_COMPILER in this build's CMakeCache.txt");
        launcher_ = cacheValue("CMAKE_CXX_COMPILER_LAUNCHER");
        if (launcher_.isEmpty()) launcher_ = QStandardPaths::findExecutable("ccache");
        // A Weft built with WEFT_SANITIZE needs its plugins and their test programs built with
        // the same sanitizers (its runtime must come first in every program).
        const QString sanitize = cacheValue("WEFT_SANITIZE");
        if (!sanitize.isEmpty()) {
            const QString flag = "-fsanitize=" + sanitize;
            sanitizerFlags_ << "-DCMAKE_CXX_FLAGS=" + flag + " -fno-omit-frame-pointer"
                            << "-DCMAKE_EXE_LINKER_FLAGS=" + flag
                            << "-DCMAKE_MODULE_LINKER_FLAGS=" + flag;
        }
    }

    void installsTheSdk() {
        const Result r = run(cmake_, {"--install", WEFT_BINARY_DIR, "--prefix", prefix_});
        QVERIFY2(r.exitCode == 0, describe("cmake --install", r));
        qInfo("installed in %.1f s", r.seconds);
        const QDir p(prefix_);
        for (const char* file :
             {"bin/weft", "bin/weft-editor", "lib/libweft.so", "lib/cmake/Weft/WeftConfig.cmake",
              "lib/cmake/Weft/WeftConfigVersion.cmake", "lib/cmake/Weft/WeftTargets.cmake",
              "lib/cmake/Weft/WeftPlugin.cmake", "include/weft/Version.h",
              "share/weft/scenes/default.yaml", "share/weft/scenes/bench/drape_xpbd.yaml",
              "share/weft/examples/tutorial/CMakeLists.txt",
              "share/weft/examples/tutorial/tests/test_box.cpp",
              "share/weft/examples/tutorial/tutorial.yaml"})
            QVERIFY2(QFileInfo::exists(p.filePath(file)), file);
        // Every public header of the framework.
        const QDir headers(QString::fromUtf8(WEFT_SOURCE_DIR) + "/framework/include/weft");
        for (const QString& header : headers.entryList({"*.h"}, QDir::Files))
            QVERIFY2(QFileInfo::exists(p.filePath("include/weft/" + header)), qPrintable(header));
        // The standard plugins, and nothing else: no test plugin, not the tutorial's library.
        QStringList standard = QDir(QString::fromUtf8(WEFT_BINARY_DIR) + "/lib/weft/plugins")
                                   .entryList({"weft_*.so"}, QDir::Files, QDir::Name);
        standard.removeAll("weft_tutorial.so");
        QVERIFY(standard.contains("weft_gravity.so"));
        QCOMPARE(QDir(p.filePath("lib/weft/plugins")).entryList({"*.so"}, QDir::Files, QDir::Name),
                 standard);
        // The package: weft::weft with Eigen found as its public dependency.
        QFile config(p.filePath("lib/cmake/Weft/WeftConfig.cmake"));
        QVERIFY(config.open(QIODevice::ReadOnly));
        const QString configText = QString::fromUtf8(config.readAll());
        QVERIFY(configText.contains("find_dependency(Eigen3"));
        QVERIFY(configText.contains("WeftPlugin.cmake"));
        QFile targets(p.filePath("lib/cmake/Weft/WeftTargets.cmake"));
        QVERIFY(targets.open(QIODevice::ReadOnly));
        const QString targetsText = QString::fromUtf8(targets.readAll());
        QVERIFY(targetsText.contains("add_library(weft::weft SHARED IMPORTED)"));
        QVERIFY(targetsText.contains("Eigen3::Eigen"));
        QVERIFY2(!targetsText.contains(QString::fromUtf8(WEFT_BINARY_DIR)),
                 "a build-tree path in the package");
        installed_ = true;
    }

    // Installed binaries find libweft through $ORIGIN: bin/ and lib/weft/plugins/ both point
    // at lib/, and none keeps a path into the build tree.
    void installedBinariesUseRelativeRunPaths() {
        QVERIFY(installed_);
        const QString readelf = QStandardPaths::findExecutable("readelf");
        QVERIFY2(!readelf.isEmpty(), "readelf (binutils) is needed to read run paths");
        const QStringList checks = {"bin/weft",
                                    "$ORIGIN/../lib",
                                    "bin/weft-editor",
                                    "$ORIGIN/../lib",
                                    "lib/weft/plugins/weft_gravity.so",
                                    "$ORIGIN/../..",
                                    "lib/weft/plugins/weft_xpbd.so",
                                    "$ORIGIN/../.."};
        for (int k = 0; k < checks.size(); k += 2) {
            const Result r = run(readelf, {"-d", prefix_ + "/" + checks[k]});
            QVERIFY2(r.exitCode == 0, describe("readelf", r));
            const auto match =
                QRegularExpression("\\((?:RUNPATH|RPATH)\\)\\s+Library r\\w*path: \\[([^]]*)\\]")
                    .match(r.out);
            QVERIFY2(match.hasMatch(), qPrintable(checks[k] + " has no run path:\n" + r.out));
            const QStringList entries = match.captured(1).split(':');
            QVERIFY2(entries.contains(checks[k + 1]),
                     qPrintable(checks[k] + ": " + match.captured(1)));
            QVERIFY2(!match.captured(1).contains(QString::fromUtf8(WEFT_BINARY_DIR)),
                     qPrintable(checks[k] + ": " + match.captured(1)));
        }
    }

    // With no WEFT_PLUGIN_PATH and no option, the installed weft loads the installed standard
    // plugins: every file beside the libweft it runs with, every one loaded.
    void installedWeftFindsTheStandardPlugins() {
        QVERIFY(installed_);
        const Result r = weft({"plugins", "--json"});
        QVERIFY2(r.exitCode == 0, describe("weft plugins --json", r));
        const QJsonObject listing = parseJson(r.out);
        const QJsonArray files = listing["plugins"].toArray();
        QCOMPARE(files.size(),
                 QDir(prefix_ + "/lib/weft/plugins").entryList({"*.so"}, QDir::Files).size());
        const QString pluginDir = canonical(prefix_ + "/lib/weft/plugins");
        for (const auto& f : files) {
            const QJsonObject file = f.toObject();
            QCOMPARE(file["status"].toString(), QString("loaded"));
            QVERIFY2(canonical(file["file"].toString()).startsWith(pluginDir + "/"),
                     qPrintable(file["file"].toString()));
        }
        const auto kinds = componentKinds(listing);
        for (const char* type :
             {"gravity", "springs", "wind", "air_drag", "aerodynamics", "pressure",
              "semi_implicit_euler", "xpbd", "implicit_euler", "plane", "sphere", "pins", "tearing",
              "stretch_limit"})
            QVERIFY2(kinds.contains(type), type);
        QVERIFY(!kinds.contains("vortex") && !kinds.contains("box"));
    }

    void installedBenchFindsItsPresets() {
        QVERIFY(installed_);
        const Result r = weft({"bench", "--sizes", "4", "--integrators", "semi_implicit_euler",
                               "--seconds", "0.01", "--repeat", "1", "--quiet"});
        QVERIFY2(r.exitCode == 0, describe("weft bench", r));
        QVERIFY2(r.out.contains("bench scene=drape-4"), qPrintable(r.out));
    }

    // The tutorial as the install ships it, built against the prefix alone.
    void buildsTheTutorialOutOfTree() {
        QVERIFY(installed_);
        const QString source = prefix_ + "/share/weft/examples/tutorial";
        tutorialBuild_ = work_.filePath("tutorial-build");
        const QByteArray failed = configureAndBuild(source, tutorialBuild_, "tutorial");
        QVERIFY2(failed.isEmpty(), failed.constData());
        QFile cache(tutorialBuild_ + "/CMakeCache.txt");
        QVERIFY(cache.open(QIODevice::ReadOnly));
        const QString cacheText = QString::fromUtf8(cache.readAll());
        QVERIFY2(cacheText.contains("Weft_DIR:PATH=" + prefix_ + "/lib/cmake/Weft"),
                 "Weft was not found in the prefix");
        QVERIFY(QFileInfo::exists(tutorialBuild_ + "/plugins/weft_tutorial.so"));
        QCOMPARE(QDir(tutorialBuild_ + "/plugins").entryList(QDir::Files),
                 QStringList{"weft_tutorial.so"});
        QString output;
        const QByteArray testFailed = runTests(tutorialBuild_, "tutorial", &output);
        QVERIFY2(testFailed.isEmpty(), testFailed.constData());
        QVERIFY2(output.contains("tutorial.vortex") && output.contains("tutorial.box"),
                 qPrintable(output));
        tutorialBuilt_ = true;
    }

    // --plugin-dir and WEFT_PLUGIN_PATH both bring its types into the installed weft, with
    // their parameters and actions; its scene runs.
    void installedWeftLoadsTheOutOfTreePlugin() {
        QVERIFY(tutorialBuilt_);
        const QString plugins = tutorialBuild_ + "/plugins";
        const Result r = weft({"plugins", "--json", "--plugin-dir", plugins});
        QVERIFY2(r.exitCode == 0, describe("weft plugins --plugin-dir", r));
        const QJsonObject listing = parseJson(r.out);
        const auto kinds = componentKinds(listing);
        QCOMPARE(kinds.value("vortex"), QString("force"));
        QCOMPARE(kinds.value("box"), QString("collider"));
        QVERIFY(kinds.contains("gravity"));  // the standard ones are still there
        const QJsonObject vortex = componentOf(listing, "vortex");
        QCOMPARE(canonical(vortex["origin"].toString()), canonical(plugins + "/weft_tutorial.so"));
        QStringList parameters;
        for (const auto& p : vortex["parameters"].toArray())
            parameters << p.toObject()["name"].toString();
        QCOMPARE(parameters, (QStringList{"center", "axis", "strength", "radius", "profile",
                                          "falloff", "sink"}));
        QCOMPARE(vortex["actions"].toArray().at(0).toObject()["name"].toString(),
                 QString("reverse"));

        QProcessEnvironment env = environment();
        env.insert("WEFT_PLUGIN_PATH", plugins);
        const Result viaEnv = run(prefix_ + "/bin/weft", {"plugins", "--json"}, env);
        QVERIFY2(viaEnv.exitCode == 0, describe("WEFT_PLUGIN_PATH=... weft plugins", viaEnv));
        QCOMPARE(componentKinds(parseJson(viaEnv.out)).value("box"), QString("collider"));

        const Result ran = weft({"run", prefix_ + "/share/weft/examples/tutorial/tutorial.yaml",
                                 "--plugin-dir", plugins, "--duration", "0.5", "--quiet"});
        QVERIFY2(ran.exitCode == 0, describe("weft run tutorial.yaml", ran));
        QVERIFY2(ran.out.contains("Vortex over a box: simulated 0.5"), qPrintable(ran.out));
    }

    // The same plugin under a second name: the second file is refused as a duplicate type,
    // and its line names both files.
    void aTypeClashNamesBothFiles() {
        QVERIFY(tutorialBuilt_);
        const QString first = canonical(tutorialBuild_ + "/plugins/weft_tutorial.so");
        QVERIFY(QDir(work_.path()).mkpath("clash"));
        const QString second = work_.filePath("clash/weft_tutorial_copy.so");
        QVERIFY(QFile::copy(first, second));
        const Result r = weft({"plugins", "--plugin-dir", tutorialBuild_ + "/plugins",
                               "--plugin-dir", work_.filePath("clash")});
        QCOMPARE(r.exitCode, 2);
        QString clashLine;
        for (const QString& line : r.out.split('\n'))
            if (line.contains("weft_tutorial_copy.so")) clashLine = line;
        QVERIFY2(clashLine.contains("duplicate type"), qPrintable(r.out));
        QVERIFY2(clashLine.contains(canonical(second)) && clashLine.contains(first),
                 qPrintable(clashLine));
        QVERIFY2(clashLine.contains("'vortex'"), qPrintable(clashLine));
    }

    // `cmake --install` of the plugin puts it beside the standard plugins of the prefix: the
    // installed weft then loads it with no option at all.
    void installedPluginIsFoundWithoutOptions() {
        QVERIFY(tutorialBuilt_);
        const Result installed = run(cmake_, {"--install", tutorialBuild_, "--prefix", prefix_});
        QVERIFY2(installed.exitCode == 0, describe("cmake --install tutorial", installed));
        const QString file = prefix_ + "/lib/weft/plugins/weft_tutorial.so";
        QVERIFY(QFileInfo::exists(file));
        const Result r = weft({"plugins", "--json"});
        QVERIFY2(r.exitCode == 0, describe("weft plugins", r));
        const QJsonObject listing = parseJson(r.out);
        QCOMPARE(canonical(componentOf(listing, "box")["origin"].toString()), canonical(file));
        QVERIFY(QFile::remove(file));  // back to the standard set for what follows
    }

    // weft new-plugin for each kind, built against the prefix: its own test passes, and the
    // installed weft loads the plugin with the one type, of that kind.
    void newPluginBuildsForEveryKind_data() {
        QTest::addColumn<QString>("kind");
        for (const char* kind : {"force", "integrator", "collider", "constraint"})
            QTest::newRow(kind) << kind;
    }
    void newPluginBuildsForEveryKind() {
        QFETCH(QString, kind);
        QVERIFY(installed_);
        const QString folder = work_.filePath("new-" + kind);
        const Result written = weft({"new-plugin", "demo", "--kind", kind, folder});
        QVERIFY2(written.exitCode == 0, describe("weft new-plugin", written));
        // What it prints to do next points at this prefix.
        QVERIFY2(written.out.contains("-DCMAKE_PREFIX_PATH=" + canonical(prefix_)),
                 qPrintable(written.out));
        const QString source = folder + "/demo";
        const QString build = source + "/build";
        const QByteArray failed =
            configureAndBuild(source, build, qPrintable("new-plugin " + kind));
        QVERIFY2(failed.isEmpty(), failed.constData());
        const QByteArray testFailed = runTests(build, qPrintable("new-plugin " + kind));
        QVERIFY2(testFailed.isEmpty(), testFailed.constData());
        const Result listed = weft({"plugins", "--json", "--plugin-dir", build + "/plugins"});
        QVERIFY2(listed.exitCode == 0, describe("weft plugins", listed));
        QCOMPARE(componentKinds(parseJson(listed.out)).value("demo"), kind);
    }

    // tests/sdk/faulty: another version's build key, a throwing constructor, a throwing step.
    void authorsMistakesAreNamed() {
        QVERIFY(installed_);
        const QString source = QString::fromUtf8(WEFT_SOURCE_DIR) + "/tests/sdk/faulty";
        const QString build = work_.filePath("faulty-build");
        const QByteArray failed = configureAndBuild(source, build, "faulty plugins");
        QVERIFY2(failed.isEmpty(), failed.constData());

        // Another compiler version: the package warns at configure time that Weft would
        // refuse the plugins.
        const Result other =
            run(cmake_, {"-S", source, "-B", work_.filePath("faulty-other-compiler"), "-G", "Ninja",
                         "-DCMAKE_PREFIX_PATH=" + prefix_, "-DCMAKE_CXX_COMPILER=" + compiler_,
                         "-DFAULTY_PRETEND_COMPILER_VERSION=99.1"});
        QVERIFY2(other.exitCode == 0, describe("configuring as another compiler", other));
        QVERIFY2(other.err.contains("Weft will refuse its plugins (build key mismatch)") &&
                     other.err.contains("99.1"),
                 qPrintable(other.err));

        // Both build keys: the plugin's (another version, the same compiler) and this Weft's.
        Result r = weft({"plugins", "--plugin-dir", build + "/other"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.out.contains("build key mismatch"), qPrintable(r.out));
        QVERIFY2(r.out.contains("built as 'weft 0.0.9; " WEFT_COMPILER_STRING), qPrintable(r.out));
        QVERIFY2(r.out.contains("this Weft is '" WEFT_BUILD_KEY_STRING "'"), qPrintable(r.out));

        // A constructor that throws, when the plugins are listed and when a scene makes one:
        // the type, the plugin file and the plugin's own message.
        const QString plugins = build + "/plugins";
        r = weft({"plugins", "--plugin-dir", plugins});
        QCOMPARE(r.exitCode, 2);
        for (const char* part :
             {"'faulty_constructor'", "weft_faulty.so", "the calibration table is missing"})
            QVERIFY2(r.err.contains(part), qPrintable(r.err));
        r = weft({"run", source + "/constructor.yaml", "--plugin-dir", plugins, "--quiet"});
        QCOMPARE(r.exitCode, 2);
        for (const char* part : {"constructor.yaml:8:", "'faulty_constructor'", "weft_faulty.so",
                                 "the calibration table is missing"})
            QVERIFY2(r.err.contains(part), qPrintable(r.err));

        // A step that throws stops the run (exit 1) naming the step, the component by its
        // scene name and type, and the plugin's message.
        r = weft({"run", source + "/step.yaml", "--plugin-dir", plugins, "--quiet"});
        QCOMPARE(r.exitCode, 1);
        for (const char* part : {"step 3", "gusts", "faulty_step", "the gust table ran out"})
            QVERIFY2(r.err.contains(part), qPrintable(r.err));
        // ... and the plugin file the component's type came from.
        QVERIFY2(r.err.contains("from plugin") && r.err.contains("weft_faulty.so"),
                 qPrintable(r.err));
    }

    void cleanupTestCase() { qInfo("the SDK test took %.1f s", clock_.elapsed() / 1000.0); }
};

QTEST_GUILESS_MAIN(TestSdk)
#include "test_sdk.moc"
