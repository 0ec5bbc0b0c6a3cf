// The check of a glTF file's references before assimp reads it (GltfReferences.h): the
// fuzzer's square (four vertices, two triangles) loads, and each broken reference made into it
// by hand is refused with what it names and what the file has, never handed to assimp.

#include "MeshFileScratch.h"

#include <weft/ClothBuilder.h>

#include <QtTest>
#include <string>

using namespace weft;

namespace {

std::string square() {
    QFile file(QStringLiteral(WEFT_SOURCE_DIR "/tests/fuzz/seeds/square.gltf"));
    if (!file.open(QIODevice::ReadOnly)) return {};
    return file.readAll().toStdString();
}

// The square with `from` replaced by `to` (once; empty when `from` is not in it).
std::string edited(const std::string& from, const std::string& to) {
    std::string text = square();
    const std::size_t at = text.find(from);
    if (at == std::string::npos) return {};
    return text.replace(at, from.size(), to);
}

}  // namespace

class TestGltfReferences : public QObject {
    Q_OBJECT
private slots:
    void theSquareLoads() {
        test::MeshFileScratch files("square.gltf");
        const Cloth cloth = loadMeshGeometry(files.write(square()));
        QCOMPARE(cloth.particleCount(), std::size_t(4));
        QCOMPARE(cloth.triangles.size(), std::size_t(2));
    }

    void brokenReferencesAreRefused_data() {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("expected");
        auto row = [](const char* name, const char* from, const char* to, const char* expected) {
            QTest::newRow(name) << QString(from) << QString(to) << QString(expected);
        };
        row("no POSITION", R"("attributes":{"POSITION":0})", R"("attributes":{"NORMAL":0})",
            "mesh 0, primitive 0: no POSITION attribute");
        row("POSITION names no accessor", R"("POSITION":0)", R"("POSITION":7)",
            "mesh 0, primitive 0's POSITION accessor is 7; the file has 2");
        row("indices name no accessor", R"("indices":1)", R"("indices":2)",
            "is not a glTF 2.0 file: primitive indices accessor out of bounds");  // tinygltf's
        row("a node names no mesh", R"("nodes":[{"mesh":0}])", R"("nodes":[{"mesh":3}])",
            "node 0's mesh is 3; the file has 1");
        row("a child that does not exist", R"("nodes":[{"mesh":0}])",
            R"("nodes":[{"mesh":0,"children":[5]}])", "node 0's child is 5; the file has 1");
        row("a node its own child", R"("nodes":[{"mesh":0}])",
            R"("nodes":[{"mesh":0,"children":[1]},{"children":[0]}])",
            "is its own ancestor; glTF's nodes form trees");
        row("a node with two parents", R"("nodes":[{"mesh":0}])",
            R"("nodes":[{"mesh":0,"children":[2]},{"children":[2]},{}])",
            "node 2 is a child of nodes 0 and 1");
        row("a scene names no node", R"("scenes":[{"nodes":[0]}])", R"("scenes":[{"nodes":[4]}])",
            "scene 0's node is 4; the file has 1");
        row("an accessor past its view", R"("count":4,"type":"VEC3")", R"("count":5,"type":"VEC3")",
            "accessor 0: 5 elements from byte 0 reach past its buffer view's 48 bytes");
        row("a view past its buffer", R"("byteOffset":48,"byteLength":12)",
            R"("byteOffset":50,"byteLength":12)",
            "buffer view 1 takes bytes 50 to 62 of a buffer of 60");
        row("a view names no buffer", R"({"buffer":0,"byteOffset":48)",
            R"({"buffer":1,"byteOffset":48)", "buffer view 1's buffer is 1; the file has 1");
        // The index view moved onto the positions' bytes: indices of 0 and 16256.
        row("an index past the vertices", R"("byteOffset":48,"byteLength":12)",
            R"("byteOffset":8,"byteLength":12)",
            "mesh 0, primitive 0: index 3 is 16256; POSITION has 4 vertices");
        row("a second attribute of another count", R"("attributes":{"POSITION":0})",
            R"("attributes":{"POSITION":0,"TEXCOORD_0":1})",
            "mesh 0, primitive 0's TEXCOORD_0 has 6 elements and POSITION 4");
        row("one index for triangles", R"("count":6,"type":"SCALAR")",
            R"("count":1,"type":"SCALAR")", "1 element for mode 4, which takes at least 3");
        row("triangles of five indices", R"("count":6,"type":"SCALAR")",
            R"("count":5,"type":"SCALAR")",
            "5 elements for mode 4, which takes at least 3 and a multiple of 3");
        row("an unknown mode", R"("mode":4)", R"("mode":9)", "mode 9 is not one of glTF's 0 to 6");
        row("a key given twice", R"("scene":0,)", R"("scene":0,"scene":0,)",
            "the key \"scene\" appears twice in one object");
        // tinygltf drops such a primitive, says so, and reads the rest.
        row("no attributes", R"("attributes":{"POSITION":0},)", "",
            "is not a glTF 2.0 file: 'attributes' property is missing in Primitive.");
        row("not JSON", R"({"asset")", R"({asset)", "is not a glTF 2.0 file: ");
    }
    void brokenReferencesAreRefused() {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, expected);
        const std::string text = edited(from.toStdString(), to.toStdString());
        QVERIFY2(!text.empty(), "the square has no such text to edit");
        test::MeshFileScratch files("square.gltf");
        const QString message = files.refusal(text);
        QVERIFY2(message.contains(expected), qPrintable(message));
    }
};

QTEST_GUILESS_MAIN(TestGltfReferences)
#include "test_gltf_references.moc"
