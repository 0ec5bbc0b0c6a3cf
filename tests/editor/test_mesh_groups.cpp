// Simulation > Mesh Groups…: the groups of the cloth's mesh file as the file gives them (see
// tests/data/skirt_groups.obj), and Pin Group pinning exactly their vertices in one undo step.

#include "EditorDocument.h"
#include "MeshGroupsDialog.h"
#include "TestSupport.h"

#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

using namespace weft;
using namespace weft::editor;

namespace {

QString dataScene(const char* name) {
    return QString::fromStdString(test::dataPath(std::string("scenes/") + name));
}

std::vector<Index> pinnedVertices(EditorDocument& doc) {
    return doc.controller().locked([&] {
        const Cloth& cloth = doc.controller().simulation().cloth();
        std::vector<Index> pinned;
        for (std::size_t p = 0; p < cloth.particleCount(); ++p)
            if (cloth.isPinned(Index(p))) pinned.push_back(Index(p));
        return pinned;
    });
}

}  // namespace

class TestMeshGroups : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void listsTheFilesGroupsAndPinsOne() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(dataScene("export_skirt.yaml"), &error), qPrintable(error));
        MeshGroupsDialog dialog(doc);
        QTableWidget* table = dialog.table();
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(table->item(0, 0)->text(), QString("hem"));
        QCOMPARE(table->item(0, 1)->text(), QString("6"));
        QCOMPARE(table->item(1, 0)->text(), QString("waist"));
        QVERIFY(dialog.colorsLabel()->text().contains("vertex colours (2 distinct)"));

        // The scene pins the file's vertices 3 and 0; the waist adds 5, 6, 2 and 7.
        QCOMPARE(pinnedVertices(doc), (std::vector<Index>{0, 3}));
        QVERIFY(!dialog.pinSelectedGroup(&error));
        table->selectRow(1);
        QVERIFY2(dialog.pinSelectedGroup(&error), qPrintable(error));
        QCOMPARE(pinnedVertices(doc), (std::vector<Index>{0, 2, 3, 5, 6, 7}));
        doc.undoStack().undo();
        QCOMPARE(pinnedVertices(doc), (std::vector<Index>{0, 3}));
    }

    void aGridHasNoGroups() {
        EditorDocument doc(test::plugins());
        QString error;
        QVERIFY2(doc.open(dataScene("cli_small.yaml"), &error), qPrintable(error));
        MeshGroupsDialog dialog(doc);
        QCOMPARE(dialog.table()->rowCount(), 0);
        QVERIFY(!dialog.pinButton()->isEnabled());
        QVERIFY(dialog.colorsLabel()->text().contains("no groups"));
    }
};

QTEST_MAIN(TestMeshGroups)
#include "test_mesh_groups.moc"
