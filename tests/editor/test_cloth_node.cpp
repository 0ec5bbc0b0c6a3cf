// The cloth as a node of the scene tree: its panel's edits build the cloth anew (one undo step
// each, components attached again, pins kept where their vertices still exist and the others
// named), and a description that does not build, or that a component refuses, changes
// nothing: the simulation goes on from where it was.

#include "ClothPanel.h"
#include "EditorDocument.h"
#include "SceneTreeModel.h"
#include "TestSupport.h"

#include <weft/Pinning.h>
#include <weft/Roles.h>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

using namespace weft;
using namespace weft::editor;

namespace {

// An 8 x 8 grid, 1 m x 1 m hanging from (0, 1, 0), pinned at vertices 0, 7 and 63.
const char* kScene = R"(weft: 1
name: cloth node
cloth:
  grid: {rows: 8, cols: 8, width: 1, height: 1, origin: [0, 1, 0]}
integrator: {type: semi_implicit_euler, dt: 0.001}
forces:
  - {type: springs}
  - {type: gravity}
constraints:
  - {type: pins, vertices: [0, 7, 63]}
)";

QString writeScene(const QTemporaryDir& dir, const char* text) {
    const QString path = dir.filePath("cloth_node.yaml");
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return {};
    file.write(text);
    return path;
}

std::size_t particles(EditorDocument& doc) {
    return doc.controller().locked(
        [&] { return doc.controller().simulation().cloth().particleCount(); });
}

double simulatedTime(EditorDocument& doc) {
    return doc.controller().locked([&] { return doc.controller().simulation().time(); });
}

// The vertices the scene's pins hold, and whether the cloth has exactly those pinned.
std::vector<Index> pinned(EditorDocument& doc, bool* clothAgrees) {
    return doc.controller().locked([&] {
        std::vector<Index> held;
        for (const auto& pins : withRole<Pinning>(doc.scene().components()))
            for (Index v : pins.role->pinnedVertices()) held.push_back(v);
        std::sort(held.begin(), held.end());
        const Cloth& cloth = doc.controller().simulation().cloth();
        *clothAgrees = true;
        for (std::size_t p = 0; p < cloth.particleCount(); ++p)
            if (cloth.isPinned(static_cast<Index>(p)) !=
                std::binary_search(held.begin(), held.end(), static_cast<Index>(p)))
                *clothAgrees = false;
        return held;
    });
}

void edit(ClothPanel& panel, const char* field, const ParamValue& value) {
    ParameterEditor* editor = panel.editor(QString::fromLatin1(field));
    QVERIFY2(editor, field);
    editor->setValue(value);
    Q_EMIT editor->valueEdited(value);  // as when the user commits the value
}

void stepTimes(EditorDocument& doc, int steps) {
    for (int k = 0; k < steps; ++k) doc.controller().stepOnce();
}

}  // namespace

class TestClothNode : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void anEditRebuildsTheClothAndUndoBringsItBack() {
        QTemporaryDir dir;
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(writeScene(dir, kScene), &error), qPrintable(error));
        ClothPanel panel(doc);
        SceneTreeModel tree(doc);
        stepTimes(doc, 5);
        QVERIFY(simulatedTime(doc) > 0);

        edit(panel, "grid.rows", std::int64_t{4});
        QCOMPARE(panel.lastError(), QString());
        QCOMPARE(particles(doc), std::size_t(32));
        QCOMPARE(simulatedTime(doc), 0.0);
        QCOMPARE(doc.undoStack().count(), 1);
        QVERIFY(doc.isModified());
        QCOMPARE(tree.data(tree.clothIndex(SceneTreeModel::TypeColumn)).toString(),
                 QString("grid 4 × 8"));
        // Vertex 63 is gone from a 4 x 8 grid: its pin is dropped and named; 0 and 7 stay.
        QCOMPARE(panel.lastNotes(), QString("pins: vertex 63 is not on the new cloth (32 vertices) "
                                            "and is no longer pinned"));
        bool agrees = false;
        QCOMPARE(pinned(doc, &agrees), (std::vector<Index>{0, 7}));
        QVERIFY(agrees);
        // Vertex (row 3, col 7) of the new grid: 1 m right, 1 m down from the origin.
        const Vec3 corner = doc.controller().locked(
            [&] { return doc.controller().simulation().cloth().x[3 * 8 + 7]; });
        QVERIFY((corner - Vec3(1, 0, 0)).norm() < 1e-6f);

        doc.undoStack().undo();
        QCOMPARE(particles(doc), std::size_t(64));
        QCOMPARE(std::get<std::int64_t>(panel.editor("grid.rows")->value()), 8);
        QCOMPARE(pinned(doc, &agrees), (std::vector<Index>{0, 7, 63}));
        QVERIFY(agrees);
        QCOMPARE(tree.data(tree.clothIndex(SceneTreeModel::TypeColumn)).toString(),
                 QString("grid 8 × 8"));
        QVERIFY(!doc.isModified());

        doc.undoStack().redo();
        QCOMPARE(particles(doc), std::size_t(32));
        QCOMPARE(pinned(doc, &agrees), (std::vector<Index>{0, 7}));
        QVERIFY(agrees);

        // Springs: switching a class off removes exactly its springs (bend on a 4 x 8 grid:
        // 4 x 6 along the rows and 2 x 8 along the columns).
        const std::size_t before = doc.controller().locked(
            [&] { return doc.controller().simulation().cloth().springs.size(); });
        edit(panel, "bend.enabled", false);
        const std::size_t after = doc.controller().locked(
            [&] { return doc.controller().simulation().cloth().springs.size(); });
        QCOMPARE(before - after, std::size_t(4 * 6 + 2 * 8));
        QCOMPARE(doc.undoStack().count(), 2);
    }

    void aDescriptionThatDoesNotBuildChangesNothing() {
        QTemporaryDir dir;
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(writeScene(dir, kScene), &error), qPrintable(error));
        ClothPanel panel(doc);
        stepTimes(doc, 5);
        const double time = simulatedTime(doc);

        edit(panel, "mesh", std::string("missing.obj"));
        QVERIFY2(panel.lastError().contains("missing.obj"), qPrintable(panel.lastError()));
        QCOMPARE(particles(doc), std::size_t(64));
        QCOMPARE(simulatedTime(doc), time);
        QCOMPARE(doc.undoStack().count(), 0);
        QCOMPARE(std::get<std::string>(panel.editor("mesh")->value()), std::string());

        // Refused by the field's own check, before any building.
        edit(panel, "grid.rows", std::int64_t{1});
        QVERIFY2(panel.lastError().startsWith("cloth.grid.rows"), qPrintable(panel.lastError()));
        QCOMPARE(std::get<std::int64_t>(panel.editor("grid.rows")->value()), 8);
        QCOMPARE(doc.undoStack().count(), 0);
        QCOMPARE(simulatedTime(doc), time);
    }

    void aComponentThatRefusesTheNewClothKeepsTheOldOne() {
        // The pillow's pressure needs a closed surface: a grid is refused by it.
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(QString::fromStdString(test::scenePath("pillow.yaml")), &error),
                 qPrintable(error));
        ClothPanel panel(doc);
        stepTimes(doc, 2);
        const double time = simulatedTime(doc);
        const std::size_t count = particles(doc);

        edit(panel, "source", std::string("grid"));
        QVERIFY2(panel.lastError().contains("pressure"), qPrintable(panel.lastError()));
        QCOMPARE(particles(doc), count);
        QCOMPARE(simulatedTime(doc), time);
        QCOMPARE(doc.undoStack().count(), 0);
        QCOMPARE(std::get<std::string>(panel.editor("source")->value()), std::string("mesh"));
        // Attached to the running cloth again: it goes on stepping.
        stepTimes(doc, 2);
        QVERIFY(simulatedTime(doc) > time);
    }

    void aMeshFileBecomesTheCloth() {
        QTemporaryDir dir;
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(writeScene(dir, kScene), &error), qPrintable(error));
        ClothPanel panel(doc);
        // 3 x 3 positions once welded: the pin on 63 is dropped, 0 and 7 stay.
        edit(panel, "mesh", test::dataPath("square_2x2.obj"));
        QCOMPARE(panel.lastError(), QString());
        QCOMPARE(particles(doc), std::size_t(9));
        QVERIFY2(panel.lastNotes().contains("vertex 63 is not on"), qPrintable(panel.lastNotes()));
        bool agrees = false;
        QCOMPARE(pinned(doc, &agrees), (std::vector<Index>{0, 7}));
        QVERIFY(agrees);
        QCOMPARE(std::get<std::string>(panel.editor("source")->value()), std::string("mesh"));
        doc.undoStack().undo();
        QCOMPARE(particles(doc), std::size_t(64));
        QCOMPARE(std::get<std::string>(panel.editor("source")->value()), std::string("grid"));
    }
};

QTEST_MAIN(TestClothNode)
#include "test_cloth_node.moc"
