// The frame the editor draws from keeps a texture seam's two sides: the particles once, the
// surface with a vertex per particle and uv (tests/data/uv_seam_shared.obj).

#include "EditorDocument.h"
#include "TestSupport.h"

#include <QtTest>
#include <set>

using namespace weft;
using namespace weft::editor;

class TestSeamFrame : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aSeamIsDrawnWithBothUvs() {
        EditorDocument doc(test::plugins());
        QString error;
        const QString scene = QString::fromStdString(test::dataPath("scenes/uv_seam_shared.yaml"));
        QVERIFY2(doc.open(scene, &error), qPrintable(error));
        const ClothFrame frame = doc.controller().frame();
        QCOMPARE(frame.positions.size(), std::size_t(6));
        const TexturedSurface& surface = frame.seamSurface;
        QCOMPARE(surface.vertexCount(), std::size_t(8));
        // Particles 1 and 4 (x = 1) twice, with u = 0.5 and u = 0.55.
        std::set<float> bottom, top;
        for (std::size_t k = 0; k < surface.vertexCount(); ++k) {
            if (surface.particle[k] == 1) bottom.insert(surface.uv[k].x());
            if (surface.particle[k] == 4) top.insert(surface.uv[k].x());
        }
        QCOMPARE(bottom, (std::set<float>{0.5f, 0.55f}));
        QCOMPARE(top, (std::set<float>{0.5f, 0.55f}));
        QCOMPARE(surface.triangles.size(), frame.triangles.size());
    }

    void aGridHasNoSeam() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(QString::fromStdString(test::dataPath("scenes/cli_small.yaml")), &error),
                 qPrintable(error));
        QCOMPARE(doc.controller().frame().seamSurface.vertexCount(), std::size_t(0));
    }
};

QTEST_MAIN(TestSeamFrame)
#include "test_seam_frame.moc"
