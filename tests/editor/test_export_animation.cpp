// File > Export Animation: the dialog (the format follows the path, a path that cannot take
// an export keeps Export off), the job on its own thread writing exactly what `weft run
// --export` writes for the same scene, and Cancel leaving no file behind.

#include "AnimationExportJob.h"
#include "ExportAnimationDialog.h"
#include "MainWindow.h"
#include "TestSupport.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace weft;
using namespace weft::editor;

namespace {

QString dataScene(const char* name) {
    return QString::fromStdString(test::dataPath(std::string("scenes/") + name));
}

QByteArray readBytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

AnimationExportSettings settingsFor(const QString& path, double end, double rate) {
    AnimationExportSettings settings;
    settings.path = path.toStdString();
    settings.startTime = 0;
    settings.endTime = end;
    settings.options.frameRate = rate;
    return settings;
}

}  // namespace

class TestExportAnimation : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void theFileMenuOffersIt() {
        MainWindow window(test::plugins());
        bool found = false;
        for (QAction* menu : window.menuBar()->actions())
            if (menu->menu())
                for (QAction* action : menu->menu()->actions())
                    found = found || action->text() == "Export &Animation…";
        QVERIFY(found);
    }

    void theDialogFollowsThePath() {
        ExportAnimationDialog dialog(QDir::temp().filePath("skirt"));
        auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        QVERIFY(dialog.pathEdit()->text().endsWith("skirt.glb"));
        QVERIFY(ok->isEnabled());
        dialog.pathEdit()->setText(QDir::temp().filePath("skirt.usda"));
        QCOMPARE(ExportFormat(dialog.formatBox()->currentData().toInt()), ExportFormat::Usda);
        QVERIFY(dialog.collidersBox()->isEnabled());
        // Choosing a format gives the path its extension.
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData(int(ExportFormat::Pc2)));
        QVERIFY(dialog.pathEdit()->text().endsWith("skirt.pc2"));
        QVERIFY(!dialog.collidersBox()->isEnabled());
        dialog.pathEdit()->setText(QDir::temp().filePath("skirt.abc"));
        QVERIFY(!ok->isEnabled());
        dialog.pathEdit()->setText(QDir::temp().filePath("skirt.mdd"));
        QVERIFY(ok->isEnabled());
        dialog.endBox()->setValue(1);
        dialog.startBox()->setValue(2);
        QVERIFY(!ok->isEnabled());
        dialog.startBox()->setValue(0.5);
        dialog.rateBox()->setValue(24);
        const AnimationExportSettings settings = dialog.settings();
        QCOMPARE(settings.startTime, 0.5);
        QCOMPARE(settings.endTime, 1.0);
        QCOMPARE(settings.options.frameRate, 24.0);
        QCOMPARE(QString::fromStdString(settings.path.filename().string()), QString("skirt.mdd"));
    }

    // The same scene through the window's export and through the command line: the same bytes.
    void theWindowWritesWhatTheCommandLineWrites_data() {
        QTest::addColumn<QString>("file");
        QTest::newRow("pc2") << "skirt.pc2";
        QTest::newRow("glb") << "skirt.glb";
        QTest::newRow("usda") << "skirt.usda";
    }
    void theWindowWritesWhatTheCommandLineWrites() {
        QFETCH(QString, file);
        QTemporaryDir dir;
        const QString cli = dir.filePath("cli_" + file);
        const auto r = test::runCli({"run", dataScene("export_skirt.yaml"), "--duration", "0.2",
                                     "--frame-rate", "100", "--export", cli, "--quiet"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));

        MainWindow window(test::plugins());
        QVERIFY(window.openFile(dataScene("export_skirt.yaml"), true));
        const QString path = dir.filePath(file);
        AnimationExportJob* job = window.startAnimationExport(settingsFor(path, 0.2, 100), true);
        QVERIFY(job);
        QSignalSpy finished(job, &AnimationExportJob::finished);
        QVERIFY(finished.wait(60000));
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        QVERIFY(finished.at(0).at(1).toString().contains("21 frames"));
        QCOMPARE(readBytes(path), readBytes(cli));
    }

    void cancelLeavesNoFile() {
        QTemporaryDir dir;
        MainWindow window(test::plugins());
        QVERIFY(window.openFile(dataScene("export_skirt.yaml"), true));
        const QString path = dir.filePath("long.glb");
        AnimationExportJob* job = window.startAnimationExport(settingsFor(path, 1e5, 30), true);
        QVERIFY(job);
        QSignalSpy finished(job, &AnimationExportJob::finished);
        job->cancel();
        QVERIFY(finished.wait(60000));
        QVERIFY(!finished.at(0).at(0).toBool());
        QVERIFY(finished.at(0).at(1).toString().contains("cancelled"));
        QVERIFY(!QFile::exists(path));
        QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries),
                 QStringList{});
    }

    void aBadPathStartsNothing() {
        MainWindow window(test::plugins());
        QVERIFY(window.openFile(dataScene("export_skirt.yaml"), true));
        QTemporaryDir dir;
        QVERIFY(!window.startAnimationExport(settingsFor(dir.filePath("x.abc"), 1, 30), true));
        QVERIFY(!window.startAnimationExport(settingsFor(dir.filePath("no/x.pc2"), 1, 30), true));
        QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries),
                 QStringList{});
    }
};

QTEST_MAIN(TestExportAnimation)
#include "test_export_animation.moc"
