// Resource limits: a mesh cloth or a mesh collider too large for the memory this process may
// use is refused up front with its estimate, as a grid is; the estimate of a mesh cloth is
// checked against the bytes the built cloth really holds.

#include "TestSupport.h"

#include <weft/ClothBuilder.h>
#include <weft/MemoryBudget.h>

#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

using namespace weft;
using weft::test::runCli;
using weft::test::scenePath;

namespace {

template <typename T>
double heldBytes(const std::vector<T>& values) {
    return double(values.capacity()) * double(sizeof(T));
}

// What a built cloth's arrays hold, counted from their capacities.
double clothBytes(const Cloth& cloth) {
    const SpringArrays& s = cloth.springs;
    return heldBytes(cloth.x) + heldBytes(cloth.v) + heldBytes(cloth.force) +
           heldBytes(cloth.restX) + heldBytes(cloth.uv) + heldBytes(cloth.mass) +
           heldBytes(cloth.invMass) + heldBytes(cloth.color) + heldBytes(s.i) + heldBytes(s.j) +
           heldBytes(s.restLength) + heldBytes(s.stiffness) + heldBytes(s.damping) +
           heldBytes(s.kind) + heldBytes(cloth.triangles.v) + heldBytes(cloth.triangles.cornerUV);
}

// Sets WEFT_MEMORY_LIMIT for as long as it lives (the child processes inherit it).
class MemoryLimit {
public:
    explicit MemoryLimit(const char* value) { qputenv("WEFT_MEMORY_LIMIT", value); }
    ~MemoryLimit() { qunsetenv("WEFT_MEMORY_LIMIT"); }
};

}  // namespace

class TestMemoryBudget : public QObject {
    Q_OBJECT
private slots:
    void limitTextIsBytesOrAUnit() {
        QCOMPARE(memoryLimitFromText("1024"), 1024.0);
        QCOMPARE(memoryLimitFromText("2K"), 2048.0);
        QCOMPARE(memoryLimitFromText("1.5G"), 1.5 * 1024 * 1024 * 1024);
        QCOMPARE(memoryLimitFromText("3m"), 3.0 * 1024 * 1024);
        QCOMPARE(memoryLimitFromText("1T"), 1024.0 * 1024 * 1024 * 1024);
        for (const char* refused : {"", "0", "-5", "abc", "1GB", "G", "nan", "inf", "12 "})
            QCOMPARE(memoryLimitFromText(refused), 0.0);
    }

    void theLimitCapsTheMachine() {
        const double machine = availableMemoryBytes();
        QVERIFY(machine > 0);
        {
            MemoryLimit limit("1M");
            QCOMPARE(availableMemoryBytes(), std::min(machine, 1024.0 * 1024));
        }
        {
            MemoryLimit limit("not a size");  // ignored, as if unset
            QCOMPARE(availableMemoryBytes(), machine);
        }
        QCOMPARE(availableMemoryBytes(), machine);
    }

    void aRefusalSaysTheEstimateAndTheMachine() {
        requireMemory("cloth", "the thing", 1000, 1000);  // exactly enough: taken
        try {
            requireMemory("cloth.mesh", "the thing", 3 * 1024 * 1024, 2 * 1024 * 1024);
            QFAIL("3 MiB were taken where 2 MiB are available");
        } catch (const BuildError& error) {
            QCOMPARE(QString::fromStdString(error.key()), QString("cloth.mesh"));
            QCOMPARE(QString(error.what()),
                     QString("the thing would need about 3 MiB of memory (3145728 bytes); this "
                             "machine has 2 MiB"));
        }
    }

    // The estimate is an upper bound of the running cloth and its initial copy, and not a
    // wild one, on meshes open (the parachute) and closed (the pillow).
    void aMeshClothsEstimateBoundsWhatItHolds() {
        for (const char* mesh : {"meshes/parachute.obj", "meshes/pillow.obj"}) {
            ClothSpec spec;
            spec.mesh = scenePath(mesh);
            const Cloth cloth = buildCloth(spec, {});
            const double held = 2 * clothBytes(cloth);
            const double estimate =
                meshClothBytes(cloth.particleCount(), cloth.triangles.size(), spec);
            QVERIFY2(estimate >= held, qPrintable(QString("%1: estimate %2 B, the cloth and its "
                                                          "copy hold %3 B")
                                                      .arg(mesh)
                                                      .arg(estimate)
                                                      .arg(held)));
            QVERIFY2(estimate <= 4 * held,
                     qPrintable(
                         QString("%1: estimate %2 B for %3 B").arg(mesh).arg(estimate).arg(held)));
        }
    }

    void aMeshClothTooLargeIsRefusedBeforeItsSprings() {
        ClothSpec spec;
        spec.mesh = scenePath("meshes/pillow.obj");
        const double estimate = meshClothBytes(770, 1536, spec);
        const QByteArray limit = QByteArray::number(qint64(estimate / 2));
        MemoryLimit capped(limit.constData());
        try {
            (void)buildCloth(spec, {});
            QFAIL("a cloth of twice the memory given was built");
        } catch (const BuildError& error) {
            QCOMPARE(QString::fromStdString(error.key()), QString("cloth.mesh"));
            const QString message = error.what();
            QVERIFY2(message.startsWith("cloth.mesh: the cloth from '") &&
                         message.contains("pillow.obj' (770 vertices, 1536 triangles) would need "
                                          "about ") &&
                         message.contains("; this machine has "),
                     qPrintable(message));
        }
    }

    // End to end, through the command line: the scene is refused with the mesh's estimate,
    // where the grid cloth beside it fits.
    void aMeshColliderTooLargeIsRefused() {
        QTemporaryDir folder;
        QVERIFY(folder.isValid());
        const QString scene = folder.filePath("collider.yaml");
        std::ofstream(scene.toStdString()) << "weft: 1\n"
                                              "cloth:\n"
                                              "  grid: {rows: 2, cols: 2, width: 1, height: 1}\n"
                                              "integrator: {type: semi_implicit_euler, dt: 0.001}\n"
                                              "colliders:\n"
                                              "  - {type: mesh, name: pillow, file: '"
                                           << scenePath("meshes/pillow.obj") << "'}\n";
        {
            MemoryLimit capped("256K");
            const auto r = runCli({"run", scene, "--steps", "1"});
            QVERIFY2(r.exitCode != 0, qPrintable(r.out + r.err));
            QVERIFY2(r.err.contains("pillow.obj' (770 vertices, 1536 triangles) would need "
                                    "about ") &&
                         r.err.contains("this machine has 256 KiB"),
                     qPrintable(r.err));
        }
        const auto r = runCli({"run", scene, "--steps", "1"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
    }
};

QTEST_GUILESS_MAIN(TestMemoryBudget)
#include "test_memory_budget.moc"
