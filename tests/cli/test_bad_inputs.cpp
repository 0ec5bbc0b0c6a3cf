// The bad-input corpus (tests/data/bad) through the command line, one row per case: `weft
// validate` and `weft run` exit with 2 and print, on stderr, one message that names the scene
// file, the line where one applies, and every text the case records. Cases that load with a
// warning exit 0 and print it; cases that fail while running make `weft run` exit 1 naming the
// step and the component, and never crash it.

#include "BadInputCorpus.h"
#include "ChildProcess.h"
#include "TestSupport.h"

#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

using weft::test::BadInputCase;
using weft::test::badInputCases;
using weft::test::runCli;

namespace {

// The arguments for one case: its scene, and a fresh --plugin-dir holding its plugins.
QStringList caseArguments(const BadInputCase& badCase, const QTemporaryDir& plugins) {
    QStringList args{badCase.file};
    if (!badCase.plugins.isEmpty() || !badCase.pluginFiles.isEmpty())
        args << "--plugin-dir" << plugins.path();
    return args;
}

void addCaseRows() {
    QTest::addColumn<int>("index");
    const auto& cases = badInputCases();
    for (std::size_t k = 0; k < cases.size(); ++k)
        QTest::newRow(qPrintable(cases[k].name)) << int(k);
}

}  // namespace

class TestBadInputs : public QObject {
    Q_OBJECT
private slots:
    // The corpus is what the README says it is; a case without an expectation proves nothing.
    void theCorpusIsComplete() {
        const auto& cases = badInputCases();
        QVERIFY2(cases.size() >= 90, qPrintable(QString::number(cases.size())));
        const QStringList outcomes{"refused", "warning", "loads", "run_fails", "export_refused"};
        for (const BadInputCase& c : cases) {
            QVERIFY2(outcomes.contains(c.outcome), qPrintable(c.name + ": " + c.outcome));
            QVERIFY2(!c.description.isEmpty(), qPrintable(c.name));
            if (c.outcome != "loads") QVERIFY2(!c.expect.isEmpty(), qPrintable(c.name));
            if (c.outcome == "warning" || c.outcome == "loads")
                QVERIFY2(!c.result.isEmpty(), qPrintable(c.name));
            QCOMPARE(c.outcome == "export_refused", !c.exportPath.isEmpty());
        }
    }

    void validate_data() { addCaseRows(); }
    void validate() {
        QFETCH(int, index);
        const BadInputCase& c = badInputCases()[std::size_t(index)];
        QTemporaryDir plugins;
        QString error;
        QVERIFY2(weft::test::fillPluginFolder(c, plugins.path(), &error), qPrintable(error));
        const auto r = runCli(QStringList{"validate"} + caseArguments(c, plugins));
        const QString what = c.name + "\nstdout: " + r.out + "\nstderr: " + r.err;
        if (c.outcome == "refused") {
            QVERIFY2(r.exitCode == 2, qPrintable(what));
            QVERIFY2(!weft::test::matchingLine(c, r.err).isEmpty(), qPrintable(what));
            QVERIFY2(!r.out.contains(": ok:"), qPrintable(what));
        } else {
            // The scene is sound: validate does not run it, so run_fails cases pass here.
            QVERIFY2(r.exitCode == 0, qPrintable(what));
            if (!c.result.isEmpty())
                QVERIFY2(r.out.contains(": ok: " + c.result + ","), qPrintable(what));
        }
        if (c.outcome == "warning") {
            const QString line = weft::test::matchingLine(c, r.err);
            QVERIFY2(line.contains(": warning: "), qPrintable(what));
        }
        if (c.outcome == "loads" || c.outcome == "run_fails" || c.outcome == "export_refused")
            QVERIFY2(!r.err.contains("warning"), qPrintable(what));
    }

    void run_data() { addCaseRows(); }
    void run() {
        QFETCH(int, index);
        const BadInputCase& c = badInputCases()[std::size_t(index)];
        QTemporaryDir plugins;
        QString error;
        QVERIFY2(weft::test::fillPluginFolder(c, plugins.path(), &error), qPrintable(error));
        // An export goes to a fresh folder, which must stay empty when the export is refused.
        QTemporaryDir exports;
        const QStringList exportArguments =
            c.exportPath.isEmpty() ? QStringList{}
                                   : QStringList{"--export", exports.filePath(c.exportPath)};
        // 2000 steps: the exploding case diverges within a few hundred (test_nonfinite_guard).
        const auto r = runCli(QStringList{"run"} + caseArguments(c, plugins) + exportArguments +
                              QStringList{"--steps", "2000", "--quiet"});
        const QString what = c.name + "\nstdout: " + r.out + "\nstderr: " + r.err;
        if (c.outcome == "export_refused") {
            // The message names the export path rather than the scene.
            QVERIFY2(r.exitCode == 2, qPrintable(what));
            QVERIFY2(r.err.startsWith("weft run: "), qPrintable(what));
            for (const QString& expected : c.expect)
                QVERIFY2(r.err.contains(expected), qPrintable(what + "\nexpected: " + expected));
            QVERIFY2(!r.out.contains("simulated"), qPrintable(what));
            QCOMPARE(QDir(exports.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries),
                     QStringList{});
        } else if (c.outcome == "refused") {
            QVERIFY2(r.exitCode == 2, qPrintable(what));
            QVERIFY2(!weft::test::matchingLine(c, r.err).isEmpty(), qPrintable(what));
        } else if (c.outcome == "run_fails") {
            QVERIFY2(r.exitCode == 1, qPrintable(what));
            const QString line = weft::test::matchingLine(c, r.err);
            QVERIFY2(line.startsWith("weft run: ") && line.contains(": simulation failed: "),
                     qPrintable(what));
            QVERIFY2(!r.out.contains("simulated"), qPrintable(what));
        } else {
            QVERIFY2(r.exitCode == 0, qPrintable(what));
            QVERIFY2(r.out.contains("2000 steps"), qPrintable(what));
            if (c.outcome == "warning")
                QVERIFY2(weft::test::matchingLine(c, r.err).contains(": warning: "),
                         qPrintable(what));
        }
    }

    // A grid of 46000 x 46000 vertices fits the index range but not the machine: it is refused
    // from its size alone. Allocated, its particle arrays alone would take 2.1e9 x 64 bytes,
    // over 125 GiB; the refused run stays within what the program itself needs (its plugins
    // and libraries, under 256 MiB) and ends at once.
    void aGridTooLargeForMemoryIsRefusedBeforeAllocating() {
        const QString scene = QStringLiteral(WEFT_TEST_DATA_DIR) + "/bad/grid_exceeds_memory.yaml";
        QElapsedTimer clock;
        clock.start();
        long maxRssKb = 0;
        const auto r = weft::test::runCliInChild({"validate", scene}, {}, &maxRssKb);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("would need about"), qPrintable(r.err));
        QVERIFY2(maxRssKb > 0 && maxRssKb < 256 * 1024, qPrintable(QString::number(maxRssKb)));
        QVERIFY2(clock.elapsed() < 20000, qPrintable(QString::number(clock.elapsed())));
        // The size is the arithmetic of Cloth.h for 2116000000 vertices, every spring class:
        // per particle 4 Vec3 + Vec2 + 2 floats = 64 bytes; springs (21 bytes each):
        // structural 2 * 46000 * 45999, shear 2 * 45999^2, bend 2 * 46000 * 45998; triangles
        // (12 bytes) 2 * 45999^2; all twice, plus 16 bytes per vertex:
        const double n = 46000.0 * 46000.0;
        const double springs = 2 * 46000.0 * 45999 + 2 * 45999.0 * 45999 + 2 * 46000.0 * 45998;
        const double bytes = 2 * (64 * n + 21 * springs + 12 * 2 * 45999.0 * 45999) + 16 * n;
        const QRegularExpression exact("\\((\\d+) bytes\\)");
        const auto match = exact.match(r.err);
        QVERIFY2(match.hasMatch(), qPrintable(r.err));
        QVERIFY2(std::abs(match.captured(1).toDouble() - bytes) < 1.0, qPrintable(r.err));
        // 1024^3 bytes per GiB, three significant digits.
        const QString gib = QString::number(bytes / (1024.0 * 1024 * 1024), 'g', 3);
        QVERIFY2(r.err.contains("about " + gib + " GiB"), qPrintable(r.err + " vs " + gib));
    }
};

QTEST_GUILESS_MAIN(TestBadInputs)
#include "test_bad_inputs.moc"
