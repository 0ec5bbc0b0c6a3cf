// A cloth loaded from a mesh file keeps the file's vertices in the file's order (OBJ `v`
// lines, PLY vertex order), its groups and its vertex colours; a texture seam keeps one
// particle with a uv per side. Positions are checked against the files as the tests read
// them, never against what the loader printed.

#include "ObjLines.h"
#include "TestSupport.h"

#include <weft/AnimationExport.h>
#include <weft/ClothBuilder.h>
#include <weft/TexturedSurface.h>
#include <weft/VertexGroups.h>

#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <set>
#include <string>
#include <vector>

using namespace weft;
using weft::test::dataPath;

namespace {

void writeText(const QString& file, const char* text) {
    std::ofstream out(file.toStdString(), std::ios::binary);
    out << text;
}

std::set<Index> asSet(const std::vector<Index>& v) { return {v.begin(), v.end()}; }

}  // namespace

class TestMeshFileOrder : public QObject {
    Q_OBJECT
private slots:
    void objKeepsItsVertexLines() {
        const std::string file = dataPath("skirt_groups.obj");
        const std::vector<Vec3> lines = test::readObjLines(file).v;
        QCOMPARE(lines.size(), std::size_t(9));
        const Cloth cloth = loadMeshGeometry(file);
        QCOMPARE(cloth.particleCount(), lines.size());
        for (std::size_t k = 0; k < lines.size(); ++k) QCOMPARE(cloth.x[k], lines[k]);
        QCOMPARE(cloth.triangles.size(), std::size_t(8));
        // The first face is `f 7 2 9`: file vertices 6, 1, 8.
        QCOMPARE(cloth.triangles.v[0], (std::array<Index, 3>{6, 1, 8}));
        // One `vt` per `v`, used alike by every face: no seam, each particle its own uv.
        const std::vector<Vec2> uvs = test::readObjLines(file).vt;
        for (std::size_t k = 0; k < uvs.size(); ++k) QCOMPARE(cloth.uv[k], uvs[k]);
        QVERIFY(cloth.triangles.cornerUV.empty());
        QVERIFY(cloth.checkConsistency().empty());
    }

    void objGroupsAndColours() {
        const Cloth cloth = loadMeshGeometry(dataPath("skirt_groups.obj"));
        // The file's comment: waist holds rows 0 and 1, hem rows 1 and 2.
        const VertexGroup* waist = findGroup(cloth, "waist");
        const VertexGroup* hem = findGroup(cloth, "hem");
        QVERIFY(waist && hem);
        QCOMPARE(asSet(waist->vertices), (std::set<Index>{3, 5, 0, 6, 2, 7}));
        QCOMPARE(asSet(hem->vertices), (std::set<Index>{6, 2, 7, 1, 8, 4}));
        QCOMPARE(findGroup(cloth, "sleeve"), nullptr);
        QCOMPARE(QString::fromStdString(groupNames(cloth)), QString("hem, waist"));
        QCOMPARE(cloth.color.size(), std::size_t(9));
        QCOMPARE(asSet(verticesOfColor(cloth, Vec3d(1, 0, 0))), (std::set<Index>{3, 5, 0}));
        QCOMPARE(verticesOfColor(cloth, Vec3d(0, 0, 1)).size(), std::size_t(6));
        QVERIFY(verticesOfColor(cloth, Vec3d(0, 1, 0)).empty());
    }

    void objectsAreGroupsToo() {
        // uv_seam.obj has the objects `left` and `right`.
        const Cloth cloth = loadMeshGeometry(dataPath("uv_seam.obj"));
        QCOMPARE(QString::fromStdString(groupNames(cloth)), QString("left, right"));
        QVERIFY(cloth.color.empty());
    }

    void plyKeepsItsVertexOrder() {
        // Faces name the vertices backwards; colours are 8-bit.
        QTemporaryDir dir;
        const QString file = dir.filePath("quad.ply");
        writeText(file, "ply\nformat ascii 1.0\nelement vertex 4\n"
                        "property float x\nproperty float y\nproperty float z\n"
                        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                        "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                        "0 1 0 10 20 30\n1 1 0 255 0 0\n1 0 0 255 0 0\n0 0 0 0 0 0\n"
                        "3 3 2 1\n3 3 1 0\n");
        const Cloth cloth = loadMeshGeometry(file.toStdString());
        QCOMPARE(cloth.particleCount(), std::size_t(4));
        QCOMPARE(cloth.x[0], Vec3(0, 1, 0));
        QCOMPARE(cloth.x[1], Vec3(1, 1, 0));
        QCOMPARE(cloth.x[2], Vec3(1, 0, 0));
        QCOMPARE(cloth.x[3], Vec3(0, 0, 0));
        QCOMPARE(cloth.triangles.v[0], (std::array<Index, 3>{3, 2, 1}));
        QCOMPARE(asSet(verticesOfColor(cloth, Vec3d(1, 0, 0))), (std::set<Index>{1, 2}));
        // 10/255 lies within half a step of 0.039, not of 0.043.
        QCOMPARE(verticesOfColor(cloth, Vec3d(0.039, 20 / 255.0, 30 / 255.0)).size(),
                 std::size_t(1));
        QVERIFY(verticesOfColor(cloth, Vec3d(0.043, 20 / 255.0, 30 / 255.0)).empty());
    }

    // A glTF's vertices in accessor order: the skirt written as glTF (one frame) and read
    // back as a cloth has the OBJ's vertices in the OBJ's order.
    void gltfKeepsItsAccessorOrder() {
        const std::string obj = dataPath("skirt_groups.obj");
        const Cloth skirt = loadMeshGeometry(obj);
        QTemporaryDir dir;
        const std::string file = dir.filePath("skirt.glb").toStdString();
        auto writer = makeAnimationWriter(file, ExportOptions{});
        writer->addFrame(skirt, {});
        writer->finish();
        const Cloth cloth = loadMeshGeometry(file);
        const std::vector<Vec3> lines = test::readObjLines(obj).v;
        QCOMPARE(cloth.particleCount(), lines.size());
        for (std::size_t k = 0; k < lines.size(); ++k) QCOMPARE(cloth.x[k], lines[k]);
        QCOMPARE(cloth.triangles.v, skirt.triangles.v);
    }

    void seamKeepsOneParticleAndTwoUvs() {
        // One `v` line per position, the edge x = 1 with u = 0.5 on the left faces and
        // u = 0.55 on the right ones.
        QTemporaryDir dir;
        const QString file = dir.filePath("seam.obj");
        writeText(file, "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                        "vt 0 0\nvt 0.5 0\nvt 0.55 0\nvt 1 0\nvt 0 1\nvt 0.5 1\nvt 0.55 1\n"
                        "vt 1 1\n"
                        "f 1/1 2/2 5/6\nf 1/1 5/6 4/5\nf 2/3 3/4 6/8\nf 2/3 6/8 5/7\n");
        const Cloth cloth = loadMeshGeometry(file.toStdString());
        QCOMPARE(cloth.particleCount(), std::size_t(6));
        QCOMPARE(cloth.x[1], Vec3(1, 0, 0));
        QCOMPARE(cloth.x[4], Vec3(1, 1, 0));
        QCOMPARE(cloth.triangles.cornerUV.size(), std::size_t(4));
        QCOMPARE(cornerUV(cloth, 0, 1), Vec2(0.5f, 0));
        QCOMPARE(cornerUV(cloth, 2, 0), Vec2(0.55f, 0));
        // Drawn and exported: the two seam particles twice, each with its side's uv.
        const TexturedSurface surface = texturedSurface(cloth);
        QCOMPARE(surface.vertexCount(), std::size_t(8));
        std::multiset<Index> shown(surface.particle.begin(), surface.particle.end());
        QCOMPARE(shown.count(1), std::size_t(2));
        QCOMPARE(shown.count(4), std::size_t(2));
        QCOMPARE(shown.count(0), std::size_t(1));
        for (std::size_t t = 0; t < cloth.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t vertex = surface.triangles[t][k];
                QCOMPARE(surface.particle[vertex], cloth.triangles.v[t][k]);
                QCOMPARE(surface.uv[vertex], cornerUV(cloth, t, k));
            }
    }

    void skippedVerticesAreNoted() {
        // Vertex 1 is used by no face: the particles after it are numbered one less.
        QTemporaryDir dir;
        const QString file = dir.filePath("stray.obj");
        writeText(file, "v 0 0 0\nv 9 9 9\nv 1 0 0\nv 0 1 0\nf 1 3 4\n");
        BuildNotes notes;
        const Cloth cloth = loadMeshGeometry(file.toStdString(), &notes);
        QCOMPARE(cloth.particleCount(), std::size_t(3));
        QCOMPARE(cloth.x[1], Vec3(1, 0, 0));
        QCOMPARE(notes.size(), std::size_t(1));
        QVERIFY2(QString::fromStdString(notes[0]).contains("1 vertex of the file belongs to no "
                                                           "triangle"),
                 notes[0].c_str());
        QVERIFY(QString::fromStdString(notes[0]).contains("from the file's vertex 1 on"));
    }
};

QTEST_GUILESS_MAIN(TestMeshFileOrder)
#include "test_mesh_file_order.moc"
