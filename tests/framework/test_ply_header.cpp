// A PLY header as Weft's reader (PlyHeader.cpp) reads it: header lines it does not know are
// skipped (an old Blender's `Created by Blender3D 247 ...`), and so are comments, even between
// an element's properties, which still belong to the element. Positions are those the files
// spell out.

#include <weft/ClothBuilder.h>

#include <QTemporaryDir>
#include <QtTest>
#include <cstring>
#include <fstream>
#include <string>

using namespace weft;

namespace {

void writeBytes(const QString& file, const std::string& bytes) {
    std::ofstream out(file.toStdString(), std::ios::binary);
    out << bytes;
}

std::string littleFloat(float value) {
    unsigned char b[4];
    std::memcpy(b, &value, 4);
    std::string out;
    for (int k = 0; k < 4; ++k) out += char(b[k]);  // the test machine is little-endian
    return out;
}

QString refusal(const QString& file) {
    try {
        loadMeshGeometry(file.toStdString());
    } catch (const BuildError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

}  // namespace

class TestPlyHeader : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        const float one = 1.0f;
        unsigned char first;
        std::memcpy(&first, &one, 1);
        if (first != 0) QSKIP("the binary case below is written for a little-endian machine");
    }

    void anOldBlendersHeaderLineLoads() {
        QTemporaryDir dir;
        const QString file = dir.filePath("wuson.ply");
        writeBytes(file, "ply\nformat ascii 1.0\n"
                         "Created by Blender3D 247 - www.blender.org, source file: 'wuson.blend'\n"
                         "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                         "0 0 0\n2 0 0\n0 3 0\n3 0 1 2\n");
        const Cloth cloth = loadMeshGeometry(file.toStdString());
        QCOMPARE(cloth.particleCount(), std::size_t(3));
        QCOMPARE(cloth.x[1], Vec3(2, 0, 0));
        QCOMPARE(cloth.x[2], Vec3(0, 3, 0));
    }

    // A comment between the vertex's properties: z still belongs to the vertex, so each
    // binary vertex is 12 bytes. (Assimp ended the properties at the comment and read 8.)
    void aCommentBetweenPropertiesKeepsThemAll() {
        QTemporaryDir dir;
        const QString file = dir.filePath("comment.ply");
        std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                            "property float x\nproperty float y\ncomment z follows\n"
                            "property float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n";
        for (float v : {0.0f, 0.0f, 2.0f, 1.0f, 0.0f, 2.0f, 0.0f, 1.0f, 2.0f})
            bytes += littleFloat(v);
        bytes += char(3);
        for (char index : {0, 1, 2}) bytes += std::string{index, 0, 0, 0};
        writeBytes(file, bytes);
        const Cloth cloth = loadMeshGeometry(file.toStdString());
        QCOMPARE(cloth.particleCount(), std::size_t(3));
        QCOMPARE(cloth.x[0], Vec3(0, 0, 2));
        QCOMPARE(cloth.x[1], Vec3(1, 0, 2));
        QCOMPARE(cloth.x[2], Vec3(0, 1, 2));
    }

    // The fuzzer's finding: a list in the vertex element, a line that ends (in a space)
    // before the list's count. Assimp asked for 32 GiB; refused with the line and its vertex.
    void aListCountMissingFromItsLineIsRefused() {
        QTemporaryDir dir;
        const QString file = dir.filePath("list.ply");
        writeBytes(file, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\n"
                         "property list uchar int vertex_indices\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                         "0 0 0 0\n1 0 0 \n0 1 0 0\n3 0 1 2\n");
        const QString message = refusal(file);
        QVERIFY2(message.contains("line 12, vertex 1: the line ends before the count of its list "
                                  "'vertex_indices'"),
                 qPrintable(message));
    }
};

QTEST_GUILESS_MAIN(TestPlyHeader)
#include "test_ply_header.moc"
