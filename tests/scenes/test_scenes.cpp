// Every scene in scenes/ loads with the standard plugins, runs two simulated seconds without
// a non-finite value and without blowing apart, and is documented in scenes/README.md.

#include "TestSupport.h"

#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <QDir>
#include <QFile>
#include <QtTest>

using namespace weft;

class TestScenes : public QObject {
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
        Scene scene;
        try {
            scene = loadScene(file.toStdString(), test::plugins());
        } catch (const SceneError& e) {
            QFAIL(e.what());
        }
        Simulation simulation(scene);
        const std::size_t particles = simulation.cloth().particleCount();
        QVERIFY(particles > 0);
        const auto steps = static_cast<long>(std::ceil(2.0 / simulation.timeStep() - 1e-9));
        try {
            for (long s = 0; s < steps; ++s) simulation.step();  // throws on a non-finite state
        } catch (const SimulationError& e) {
            QFAIL(e.what());
        }
        QVERIFY(std::abs(simulation.time() - 2.0) < 1e-6);
        const ClothStats stats = measure(simulation.cloth());
        // A cloth that blew apart has springs at many times their rest length; a torn one has
        // no remaining spring past its tearing ratio (at most 1.5 in these scenes).
        QVERIFY2(stats.maxStrain < 1.0, qPrintable(QString("max strain %1").arg(stats.maxStrain)));
        QVERIFY(std::isfinite(stats.kineticEnergy));
        // Contact colliders hold every particle outside them (within a millimetre).
        for (const auto& collider : scene.colliders) {
            if (!collider->params().contains("response") ||
                collider->params().getString("response") != "contact")
                continue;
            for (const Vec3& p : simulation.cloth().x)
                QVERIFY2(collider->signedDistance(p) > -1e-3,
                         qPrintable(QString("%1 inside %2")
                                        .arg(collider->signedDistance(p))
                                        .arg(QString::fromStdString(collider->name()))));
        }
    }

    void everySceneIsDocumented() {
        QFile readme(QString::fromStdString(test::scenePath("README.md")));
        QVERIFY(readme.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(readme.readAll());
        const QDir dir(QString::fromStdString(test::scenePath("")));
        for (const QString& name : dir.entryList({"*.yaml"}, QDir::Files))
            QVERIFY2(text.contains("`" + name + "`"),
                     qPrintable(name + " has no line in scenes/README.md"));
    }
};

QTEST_GUILESS_MAIN(TestScenes)
#include "test_scenes.moc"
