// Weft's own STL reader (StlReader.h) through the mesh loader: binary and ASCII files of the
// same square give the same cloth, a binary file that starts with `solid` reads as binary,
// keywords read in any case, each named solid becomes a vertex group, and a file that is no
// STL, ends early or holds a corner that is no finite number is refused with its line (ASCII)
// or its facet and byte (binary). The files are written here, byte by byte for binary.

#include "MeshFileScratch.h"

#include <weft/ClothBuilder.h>

#include <QTemporaryDir>
#include <QtTest>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace weft;

namespace {

using Facet = std::array<Vec3, 3>;

// The square (0,0,1) (2,0,1) (2,3,1) (0,3,1) as two facets.
const std::vector<Facet> kSquare = {
    Facet{Vec3(0, 0, 1), Vec3(2, 0, 1), Vec3(2, 3, 1)},
    Facet{Vec3(0, 0, 1), Vec3(2, 3, 1), Vec3(0, 3, 1)},
};

std::string littleEndian32(std::uint32_t value) {
    std::string bytes(4, '\0');
    for (int k = 0; k < 4; ++k) bytes[k] = static_cast<char>(value >> (8 * k));
    return bytes;
}

std::string littleEndianFloat(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return littleEndian32(bits);
}

// A binary STL: its 80-byte header text, the facet count (the facets' own unless given), and
// each facet's normal (0 0 1), corners and two attribute bytes.
std::string binaryStl(const std::vector<Facet>& facets, const std::string& header = "binary",
                      std::uint32_t count = std::numeric_limits<std::uint32_t>::max()) {
    std::string out = header;
    out.resize(80, ' ');
    out += littleEndian32(count == std::numeric_limits<std::uint32_t>::max()
                              ? std::uint32_t(facets.size())
                              : count);
    for (const Facet& facet : facets) {
        for (const float n : {0.0f, 0.0f, 1.0f}) out += littleEndianFloat(n);
        for (const Vec3& corner : facet)
            for (int a = 0; a < 3; ++a) out += littleEndianFloat(corner[a]);
        out += std::string(2, '\0');
    }
    return out;
}

std::string asciiFacets(const std::vector<Facet>& facets) {
    std::string out;
    for (const Facet& facet : facets) {
        out += "  facet normal 0 0 1\n    outer loop\n";
        for (const Vec3& c : facet)
            out += "      vertex " + std::to_string(c.x()) + " " + std::to_string(c.y()) + " " +
                   std::to_string(c.z()) + "\n";
        out += "    endloop\n  endfacet\n";
    }
    return out;
}

std::string asciiStl(const std::vector<Facet>& facets, const std::string& name = "square") {
    return "solid " + name + "\n" + asciiFacets(facets) + "endsolid " + name + "\n";
}

struct StlFiles : test::MeshFileScratch {
    StlFiles() : MeshFileScratch("mesh.stl") {}
};

// The square's four corners, numbered as the file first gives them, and its two triangles.
void verifySquare(const Cloth& cloth) {
    const std::vector<Vec3> particles = {{0, 0, 1}, {2, 0, 1}, {2, 3, 1}, {0, 3, 1}};
    QCOMPARE(cloth.particleCount(), particles.size());
    for (std::size_t k = 0; k < particles.size(); ++k) QCOMPARE(cloth.x[k], particles[k]);
    QCOMPARE(cloth.triangles.size(), std::size_t(2));
    QCOMPARE(cloth.triangles.v[0], (std::array<Index, 3>{0, 1, 2}));
    QCOMPARE(cloth.triangles.v[1], (std::array<Index, 3>{0, 2, 3}));
}

}  // namespace

class TestStlReader : public QObject {
    Q_OBJECT
private slots:
    void binaryAndAsciiGiveTheSameSquare() {
        StlFiles files;
        verifySquare(loadMeshGeometry(files.write(binaryStl(kSquare))));
        verifySquare(loadMeshGeometry(files.write(asciiStl(kSquare))));
        // The extension in any case.
        verifySquare(loadMeshGeometry(files.write(asciiStl(kSquare), "MESH.STL")));
    }

    // Many exporters write `solid` at the start of a binary file's header; its length
    // matching its facet count is what makes it binary.
    void aBinaryFileThatStartsWithSolidReadsAsBinary() {
        StlFiles files;
        verifySquare(loadMeshGeometry(files.write(binaryStl(kSquare, "solid exported"))));
    }

    void keywordsReadInAnyCaseWithAnySpacing() {
        StlFiles files;
        const std::string text =
            "SOLID Square\r\n"
            "Facet Normal 0 0 +1\r\n\tOuter Loop\r\n"
            "VERTEX 0 0 1e0\r\n vertex +2.0 0 1\r\nvertex 2 3 1 \r\n"
            "EndLoop\r\nEndFacet\r\n"
            "facet normal 0 0 1 outer loop vertex 0 0 1 vertex 2 3 1 vertex 0 3 1 endloop "
            "endfacet\n"
            "ENDSOLID\n\n  \n";
        verifySquare(loadMeshGeometry(files.write(text)));
    }

    // An ASCII file of several solids: each named one a vertex group, as assimp's node of
    // that name was; an unnamed solid is in none.
    void namedSolidsBecomeVertexGroups() {
        StlFiles files;
        const std::string text =
            asciiStl({kSquare[0]}, "left") + asciiStl({kSquare[1]}, "right") + "solid\n" +
            asciiFacets({Facet{Vec3(2, 0, 1), Vec3(4, 0, 1), Vec3(2, 3, 1)}}) + "endsolid\n";
        const Cloth cloth = loadMeshGeometry(files.write(text));
        QCOMPARE(cloth.particleCount(), std::size_t(5));
        QCOMPARE(cloth.triangles.size(), std::size_t(3));
        QCOMPARE(cloth.groups.size(), std::size_t(2));
        QCOMPARE(cloth.groups[0].name, std::string("left"));
        QCOMPARE(cloth.groups[0].vertices, (std::vector<Index>{0, 1, 2}));
        QCOMPARE(cloth.groups[1].name, std::string("right"));
        QCOMPARE(cloth.groups[1].vertices, (std::vector<Index>{0, 2, 3}));
    }

    void badFilesAreRefusedWithTheirPlace_data() {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("expected");
        auto row = [](const char* name, const std::string& bytes, const char* expected) {
            QTest::newRow(name) << QByteArray(bytes.data(), qsizetype(bytes.size()))
                                << QString(expected);
        };
        const std::string facet = asciiFacets({kSquare[0]});
        row("neither binary nor ASCII", "hello, mesh\n",
            "is no STL: an ASCII STL starts with `solid` ('hello,' here), and a binary STL has "
            "at least 84 bytes and the file has 12");
        row("only spaces", "  \n\n", "starts with `solid` (the end of the file here)");
        row("a binary count that the length does not match", binaryStl(kSquare, "binary", 3),
            "its bytes 80 to 83 give 3 facets, which take 234 bytes as binary STL, and the file "
            "has 184");
        row("a binary file that starts with solid and is too short",
            binaryStl(kSquare, "solid exported", 5),
            "(ASCII STL): line 1: expected `facet normal` or `endsolid` in solid 1, found the end "
            "of the file (the file is not text; its bytes 80 to 83 give 5 facets");
        row("the file ends inside a facet", "solid s\n facet normal 0 0 1\n  outer loop\n",
            "(ASCII STL): line 3: expected `vertex` for corner 1 in facet 1 in solid 1 (a facet "
            "has three), found the end of the file");
        row("no endsolid", "solid s\n" + facet,
            "line 8: expected `facet normal` or `endsolid` in solid 1, found the end of the file");
        row("four corners",
            "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
            "vertex 0 1 0\nendloop\nendfacet\nendsolid s\n",
            "line 7: expected `endloop` after three corners in facet 1 in solid 1, found 'vertex'");
        row("a word for a number", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 x 0\n",
            "line 4: expected a number (y of corner 1 in facet 1 in solid 1), found 'x'");
        row("a number with a tail", "solid s\nfacet normal 0 0 1z\n",
            "line 2: expected a number (the normal's z in facet 1 in solid 1), found '1z'");
        row("a number beyond single precision",
            "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1e39\n",
            "line 4: expected a number (z of corner 1 in facet 1 in solid 1), found '1e39'");
        row("an infinite corner",
            "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex inf 0 0\n",
            "line 5: corner 2 in facet 1 in solid 1 is not finite");
        row("a second facet without normal", "solid s\n" + facet + "facet 0 0 1\n",
            "line 9: expected `normal` after `facet` in facet 2 in solid 1, found '0'");
        row("something after endsolid", asciiStl({kSquare[0]}) + "trailing words\n",
            "line 10: expected `solid` or nothing after `endsolid`, found 'trailing'");
        row("a binary corner that is not finite",
            binaryStl({kSquare[0],
                       Facet{Vec3(0, 0, 1), Vec3(std::numeric_limits<float>::quiet_NaN(), 0, 1),
                             Vec3(0, 3, 1)}}),
            "(binary STL): corner 2 of facet 2 (byte 158) is not finite");
    }
    void badFilesAreRefusedWithTheirPlace() {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, expected);
        StlFiles files;
        const QString message = files.refusal(bytes.toStdString());
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

    // A binary file of no facet has no triangle: the loader's own refusal.
    void aBinaryFileOfNoFacetHasNoTriangles() {
        StlFiles files;
        QVERIFY(files.refusal(binaryStl({})).contains("has no triangles"));
    }
};

QTEST_GUILESS_MAIN(TestStlReader)
#include "test_stl_reader.moc"
