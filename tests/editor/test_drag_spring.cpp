// The mouse's drag as a stiff but finite spring (DragSpring.h): its force never exceeds the
// maximum, it pulls a free particle towards the cursor, and dragging a particle of the stiff
// drape-128 (the xpbd bench preset at 128 x 128) half a metre keeps the strain bounded, where
// the old infinitely stiff drag stretched springs to twenty times their length.

#include "DragSpring.h"
#include "EditorDocument.h"
#include "TestSupport.h"

#include <weft/Stats.h>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace weft;
using namespace weft::editor;

namespace {

// scenes/bench/drape_xpbd.yaml at N = 128, as `weft bench` sets it: 128 x 128, pinned at the
// two corners of the first row. Written to `dir`.
QString drape128(const QTemporaryDir& dir) {
    QFile preset(QString::fromStdString(test::scenePath("bench/drape_xpbd.yaml")));
    if (!preset.open(QIODevice::ReadOnly)) return {};
    QString text = QString::fromUtf8(preset.readAll());
    const QString grid = "rows: 64, cols: 64", pins = "vertices: [0, 63]";
    if (!text.contains(grid) || !text.contains(pins)) return {};
    text.replace(grid, "rows: 128, cols: 128").replace(pins, "vertices: [0, 127]");
    const QString path = dir.filePath("drape128.yaml");
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly)) return {};
    out.write(text.toUtf8());
    return path;
}

}  // namespace

class TestDragSpring : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void theForceIsBoundedAndPullsTowardsTheTarget() {
        DragSpringSettings s;
        s.stiffness = 1000;
        s.maxForce = 2;
        const Vec3 x(0, 0, 0), rest = Vec3::Zero();
        // Far away: the maximum, along the pull.
        Vec3 f = dragSpringForce(x, rest, Vec3(0, 5, 0), 0.001f, 1.0f / 60, s);
        QVERIFY(std::abs(f.norm() - 2.0f) < 1e-5f);
        QVERIFY(f.normalized().isApprox(Vec3(0, 1, 0)));
        // Near: the spring's k d, lessened by the implicit step's 1 + h c / m + h^2 k / m.
        const float m = 0.5f, h = 1e-4f;
        f = dragSpringForce(x, rest, Vec3(0.001f, 0, 0), m, h, s);
        const double c = 2 * std::sqrt(1000.0 * m);
        const double expected = 1000 * 0.001 / (1 + h * c / m + h * h * 1000 / m);
        QVERIFY2(std::abs(f.x() - expected) < 1e-6, qPrintable(QString::number(f.x())));
        // Any stiffness, mass, step and offset: never more than the maximum.
        for (double k : {1.0, 1e3, 1e7})
            for (float mass : {1e-6f, 1e-3f, 10.0f})
                for (float step : {1e-5f, 1.0f / 60})
                    for (float d : {1e-4f, 0.5f, 100.0f}) {
                        s.stiffness = k;
                        const Vec3 g =
                            dragSpringForce(x, Vec3(3, -2, 1), Vec3(d, 0, 0), mass, step, s);
                        QVERIFY(g.allFinite());
                        QVERIFY(g.norm() <= float(s.maxForce) * (1 + 1e-5f));
                    }
        // A pinned particle (no mass) gets none.
        QVERIFY(dragSpringForce(x, rest, Vec3(1, 0, 0), 0, h, s).isZero());
    }

    void draggingDrape128KeepsTheStrainBounded() {
        QTemporaryDir dir;
        const QString path = drape128(dir);
        QVERIFY(!path.isEmpty());
        // The middle of the free far edge, pulled about half a metre up and sideways while the
        // cloth falls from flat to hanging; compared with the same run without the drag.
        const Index p = 127 * 128 + 64;
        const Vec3 pull(0.4f, 0.3f, 0);
        const int moving = 20, holding = 30;
        struct Run {
            Vec3 start, end;
            double maxStrain = 0, maxForce = 0, limit = 0;
        };
        const auto run = [&](bool drag) {
            Run r;
            EditorDocument doc(test::plugins());
            QString error;
            if (!doc.open(path, &error)) qFatal("%s", qPrintable(error));
            SimulationController& controller = doc.controller();
            r.limit = controller.dragSpring().maxForce;
            controller.stepOnce();
            r.start = controller.frame().positions[p];
            if (drag) controller.beginDrag(p);
            for (int k = 1; k <= moving + holding; ++k) {
                if (drag)
                    controller.dragTo(r.start + pull * float(std::min(k, moving)) / float(moving));
                controller.stepOnce();
                r.maxForce = std::max(r.maxForce, double(controller.dragForce().norm()));
                r.maxStrain = std::max(r.maxStrain, controller.stats().maxStrain);
            }
            r.end = controller.frame().positions[p];
            controller.endDrag();
            return r;
        };
        const Run free = run(false), dragged = run(true);
        const Vec3 target = free.start + pull;
        const float freeMiss = (free.end - target).norm(),
                    draggedMiss = (dragged.end - target).norm();
        qInfo("max drag force %.4g N (limit %.4g N); max strain %.4g dragged, %.4g free; "
              "%.3g m from the target dragged, %.3g m free",
              dragged.maxForce, dragged.limit, dragged.maxStrain, free.maxStrain,
              double(draggedMiss), double(freeMiss));
        QVERIFY(dragged.maxForce > 0);
        QVERIFY(dragged.maxForce <= dragged.limit * (1 + 1e-5));
        // The cloth is pulled, not torn apart: its springs stretch by a few per cent at most.
        QVERIFY2(dragged.maxStrain < 0.1, qPrintable(QString::number(dragged.maxStrain)));
        // And the pull told: the 2 N hold up some of the 10 N cloth as it swings down.
        QVERIFY(draggedMiss < freeMiss - 0.2f);
    }

    void nothingMovesWhilePausedAndTheDragEnds() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY(doc.open(QString::fromStdString(test::dataPath("scenes/cli_small.yaml")), &error));
        SimulationController& controller = doc.controller();
        // A pull well beyond the springs' 200 N/m holding this 0.1 kg cloth.
        DragSpringSettings strong;
        strong.maxForce = 20;
        controller.setDragSpring(strong);
        const Vec3 before = controller.frame().positions[12];
        controller.beginDrag(12);
        controller.dragTo(before + Vec3(0.2f, 0.1f, 0));
        QCOMPARE(controller.frame().positions[12], before);
        QCOMPARE(controller.dragTarget(), std::optional<Vec3>(before + Vec3(0.2f, 0.1f, 0)));
        for (int k = 0; k < 200; ++k) controller.stepOnce();
        const Vec3 after = controller.frame().positions[12];
        QVERIFY((after - (before + Vec3(0.2f, 0.1f, 0))).norm() <
                (before - (before + Vec3(0.2f, 0.1f, 0))).norm() / 2);
        controller.endDrag();
        QCOMPARE(controller.dragTarget(), std::nullopt);
        QVERIFY(controller.dragForce().isZero());
        QVERIFY(controller.locked([&] { return !controller.simulation().cloth().isPinned(12); }));
    }
};

QTEST_MAIN(TestDragSpring)
#include "test_drag_spring.moc"
