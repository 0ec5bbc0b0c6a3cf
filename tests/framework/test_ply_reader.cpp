// Weft's own PLY reader (PlyReader.h) through the mesh loader: ASCII, binary little- and
// big-endian files of the same square give the same cloth, every scalar type reads, faces
// are fanned as assimp's Triangulate fanned them, colours are scaled as assimp scaled them,
// and a file whose counts, lists or indices do not fit is refused with its place. Positions
// are the ones written into the files below, never what the loader printed.

#include "MeshFileScratch.h"

#include <weft/ClothBuilder.h>

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace weft;

namespace {

// One value of an item and the PLY type it is written as.
struct Value {
    std::string type;
    double value;
};
using Item = std::vector<Value>;

bool isInteger(const std::string& type) {
    return type != "float" && type != "float32" && type != "double" && type != "float64";
}

std::size_t sizeOf(const std::string& type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "double" || type == "float64") return 8;
    return 4;
}

// The bytes of a value in the type's binary form, least significant first.
std::string littleEndianBytes(const Value& v) {
    unsigned char b[8] = {};
    if (v.type == "float" || v.type == "float32") {
        const float f = float(v.value);
        std::memcpy(b, &f, 4);
    } else if (v.type == "double" || v.type == "float64") {
        std::memcpy(b, &v.value, 8);
    } else {
        // Two's complement: the low bytes of the 64-bit integer.
        const auto n = std::uint64_t(std::int64_t(v.value));
        for (int k = 0; k < 8; ++k) b[k] = static_cast<unsigned char>(n >> (8 * k));
    }
    const float one = 1.0f;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    // Floats were copied in this machine's order; integers were made little-endian above.
    if (first != 0 && !isInteger(v.type)) std::reverse(b, b + sizeOf(v.type));
    return std::string(reinterpret_cast<const char*>(b), sizeOf(v.type));
}

// A PLY file: `format` is ascii, binary_little_endian or binary_big_endian; `elements` the
// header's element and property lines; every item one line (ASCII) or its bytes (binary).
std::string plyFile(const std::string& format, const std::string& elements,
                    const std::vector<Item>& items) {
    std::string out = "ply\nformat " + format + " 1.0\n" + elements + "end_header\n";
    for (const Item& item : items) {
        if (format == "ascii") {
            std::ostringstream line;
            line.precision(17);
            for (std::size_t k = 0; k < item.size(); ++k) line << (k ? " " : "") << item[k].value;
            out += line.str() + "\n";
            continue;
        }
        for (const Value& v : item) {
            std::string bytes = littleEndianBytes(v);
            if (format == "binary_big_endian") std::reverse(bytes.begin(), bytes.end());
            out += bytes;
        }
    }
    return out;
}

// The unit square (0,0,1) (2,0,1) (2,3,1) (0,3,1) as one quad, its coordinates of type
// `coordinate`, its corner list counted by `count` and indexed by `index`.
std::string square(const std::string& format, const std::string& coordinate,
                   const std::string& count = "uchar", const std::string& index = "int") {
    const std::string elements = "element vertex 4\nproperty " + coordinate + " x\nproperty " +
                                 coordinate + " y\nproperty " + coordinate +
                                 " z\nelement face 1\nproperty list " + count + " " + index +
                                 " vertex_indices\n";
    std::vector<Item> items;
    for (const auto& [x, y] : {std::pair{0, 0}, {2, 0}, {2, 3}, {0, 3}})
        items.push_back({{coordinate, double(x)}, {coordinate, double(y)}, {coordinate, 1}});
    items.push_back({{count, 4}, {index, 0}, {index, 1}, {index, 2}, {index, 3}});
    return plyFile(format, elements, items);
}

const std::vector<Vec3> kSquare = {{0, 0, 1}, {2, 0, 1}, {2, 3, 1}, {0, 3, 1}};

const char* const kFormats[] = {"ascii", "binary_little_endian", "binary_big_endian"};

const char* const kScalarTypes[] = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                    "float", "double", "int8",    "uint8",  "int16", "uint16",
                                    "int32", "uint32", "float32", "float64"};

struct PlyFiles : test::MeshFileScratch {
    PlyFiles() : MeshFileScratch("mesh.ply") {}
};

void verifySquare(const Cloth& cloth) {
    QCOMPARE(cloth.particleCount(), kSquare.size());
    for (std::size_t k = 0; k < kSquare.size(); ++k) QCOMPARE(cloth.x[k], kSquare[k]);
    QCOMPARE(cloth.triangles.size(), std::size_t(2));
    QCOMPARE(cloth.triangles.v[0], (std::array<Index, 3>{0, 1, 2}));
    QCOMPARE(cloth.triangles.v[1], (std::array<Index, 3>{0, 2, 3}));
    QVERIFY(cloth.color.empty());
}

}  // namespace

class TestPlyReader : public QObject {
    Q_OBJECT
private slots:
    void theThreeFormatsGiveTheSameSquare_data() {
        QTest::addColumn<QString>("format");
        for (const char* format : kFormats) QTest::newRow(format) << QString(format);
    }
    void theThreeFormatsGiveTheSameSquare() {
        QFETCH(QString, format);
        PlyFiles files;
        verifySquare(loadMeshGeometry(files.write(square(format.toStdString(), "float"))));
    }

    // Every scalar type as the coordinates, and every integer type as the list's count and
    // its indices, in every format.
    void everyScalarTypeReads_data() {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QString>("type");
        for (const char* format : kFormats)
            for (const char* type : kScalarTypes)
                QTest::newRow((std::string(format) + " " + type).c_str())
                    << QString(format) << QString(type);
    }
    void everyScalarTypeReads() {
        QFETCH(QString, format);
        QFETCH(QString, type);
        const std::string t = type.toStdString();
        PlyFiles files;
        const std::string list = isInteger(t) ? t : std::string("int");
        verifySquare(loadMeshGeometry(files.write(square(format.toStdString(), t, list, list))));
    }

    // Values no integer holds, in both floating-point types and formats.
    void fractionsAndNegativesRead_data() {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QString>("type");
        for (const char* format : kFormats)
            for (const char* type : {"float", "double"})
                QTest::newRow((std::string(format) + " " + type).c_str())
                    << QString(format) << QString(type);
    }
    void fractionsAndNegativesRead() {
        QFETCH(QString, format);
        QFETCH(QString, type);
        const std::string t = type.toStdString();
        const std::vector<Vec3> corners = {{-0.25f, 0.5f, 1e-3f},
                                           {1.5f, -0.75f, 0},
                                           {0, 2.125f, -4}};
        std::vector<Item> items;
        for (const Vec3& c : corners) items.push_back({{t, c.x()}, {t, c.y()}, {t, c.z()}});
        items.push_back({{"uchar", 3}, {"int", 0}, {"int", 1}, {"int", 2}});
        PlyFiles files;
        const Cloth cloth = loadMeshGeometry(files.write(
            plyFile(format.toStdString(),
                    "element vertex 3\nproperty " + t + " x\nproperty " + t + " y\nproperty " + t +
                        " z\nelement face 1\nproperty list uchar int vertex_indices\n",
                    items)));
        QCOMPARE(cloth.particleCount(), std::size_t(3));
        // 1e-3 is no float: it is the float nearest it, as any reader of single precision has it.
        for (std::size_t k = 0; k < 3; ++k) QCOMPARE(cloth.x[k], corners[k]);
    }

    // A convex quad is fanned from its first corner; a concave one from its concave corner
    // (vertex 1 here: (2,0) (0.5,0.5) (0,2) (0,0) is a dart pointing at (0,0)), whose diagonal
    // is the one inside it; a pentagon from its first corner.
    void facesAreFanned() {
        PlyFiles files;
        const Cloth dart = loadMeshGeometry(files.write(
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n2 0 0\n0.5 0.5 0\n0 2 0\n0 0 0\n4 0 1 2 3\n"));
        QCOMPARE(dart.triangles.size(), std::size_t(2));
        QCOMPARE(dart.triangles.v[0], (std::array<Index, 3>{1, 2, 3}));
        QCOMPARE(dart.triangles.v[1], (std::array<Index, 3>{1, 3, 0}));

        const Cloth pentagon = loadMeshGeometry(files.write(
            "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n2 0 0\n3 1 0\n1 3 0\n-1 1 0\n5 0 1 2 3 4\n"));
        QCOMPARE(pentagon.triangles.size(), std::size_t(3));
        QCOMPARE(pentagon.triangles.v[0], (std::array<Index, 3>{0, 1, 2}));
        QCOMPARE(pentagon.triangles.v[1], (std::array<Index, 3>{0, 2, 3}));
        QCOMPARE(pentagon.triangles.v[2], (std::array<Index, 3>{0, 3, 4}));
    }

    // Points and lines among the faces are no cloth; the triangles beside them are.
    void facesOfFewerThanThreeCornersAreSkipped() {
        PlyFiles files;
        const Cloth cloth = loadMeshGeometry(files.write(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n0\n1 2\n2 0 1\n3 0 1 2\n"));
        QCOMPARE(cloth.triangles.size(), std::size_t(1));
        QCOMPARE(cloth.triangles.v[0], (std::array<Index, 3>{0, 1, 2}));
    }

    // Float colours as they are, 8-bit ones over 255, a missing channel 0, alpha ignored;
    // other elements and properties (normals, a quality, a material list) skipped.
    void coloursAndSkippedProperties() {
        PlyFiles files;
        const Cloth floats = loadMeshGeometry(
            files.write("ply\nformat ascii 1.0\ncomment colours as floats\nelement vertex 3\n"
                        "property float x\nproperty float y\nproperty float z\nproperty float nx\n"
                        "property float red\nproperty float green\nproperty float blue\n"
                        "property float alpha\nproperty list uchar float extra\nelement face 1\n"
                        "property list uchar int vertex_indices\nproperty uchar quality\n"
                        "element material 1\nproperty float shininess\nend_header\n"
                        "0 0 0 9 0.25 0.5 1 0.125 2 7 7\n1 0 0 9 1 0 0 1 0\n0 1 0 9 0 0 0 0 1 7\n"
                        "3 0 1 2 200\n5.5\n"));
        QCOMPARE(floats.particleCount(), std::size_t(3));
        QCOMPARE(floats.x[2], Vec3(0, 1, 0));
        QCOMPARE(floats.color.size(), std::size_t(3));
        QCOMPARE(floats.color[0], Vec3(0.25f, 0.5f, 1));
        QCOMPARE(floats.color[1], Vec3(1, 0, 0));

        const Cloth bytes = loadMeshGeometry(files.write(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nelement face 1\n"
            "property list uchar int vertex_indices\nend_header\n"
            "0 0 0 255\n1 0 0 0\n0 1 0 51\n3 0 1 2\n"));
        QCOMPARE(bytes.color.size(), std::size_t(3));
        QCOMPARE(bytes.color[0], Vec3(1, 0, 0));
        QCOMPARE(bytes.color[1], Vec3(0, 0, 0));
        QCOMPARE(bytes.color[2], Vec3(0.2f, 0, 0));
    }

    // A PLY file's texture coordinates (s and t, as Blender writes them) become the uvs.
    void textureCoordinates() {
        PlyFiles files;
        const Cloth cloth = loadMeshGeometry(files.write(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nproperty float s\nproperty float t\nelement face 1\n"
            "property list uchar int vertex_indices\nend_header\n"
            "0 0 0 0.25 0.75\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"));
        QCOMPARE(cloth.uv[0], Vec2(0.25f, 0.75f));
        QCOMPARE(cloth.uv[1], Vec2(1, 0));
    }

    // Windows line ends, a leading `+`, blank lines and tabs read as the spec's spaces do.
    void asciiLayoutVariants() {
        PlyFiles files;
        verifySquare(loadMeshGeometry(
            files.write("ply\r\nformat ascii 1.0\r\nelement vertex 4\r\nproperty float x\r\n"
                        "property float y\r\nproperty float z\r\nelement face 1\r\n"
                        "property list uchar int vertex_indices\r\nend_header\r\n"
                        "0 0 1\r\n+2 0 1\r\n\r\n2\t3 1\r\n0 3 1.0e0\r\n4 0 1 2 3\r\n")));
    }

    // An element's count beyond what the data can hold is refused before anything is
    // allocated for it: an ASCII vertex takes at least 6 bytes, a binary one 12.
    void aCountBeyondTheFileIsRefused() {
        PlyFiles files;
        std::string ascii = square("ascii", "float");
        ascii.replace(ascii.find("vertex 4"), 8, "vertex 400000000");
        QString message = files.refusal(ascii);
        QVERIFY2(message.contains("mesh.ply': element 'vertex' (PLY header line 3) declares "
                                  "400000000 items, and the ") &&
                     message.contains("(each takes at least 6 bytes)"),
                 qPrintable(message));
        std::string binary = square("binary_little_endian", "float");
        binary.replace(binary.find("face 1"), 6, "face 99");
        message = files.refusal(binary);
        QVERIFY2(message.contains("element 'face' (PLY header line 7) declares 99 items, and "
                                  "the 17 bytes of data left hold at most 17"),
                 qPrintable(message));
    }

    // A list's count beyond what is left: of its line (ASCII), of the file (binary).
    void aListCountBeyondWhatIsLeftIsRefused() {
        PlyFiles files;
        std::string ascii = square("ascii", "float");
        ascii.replace(ascii.rfind("4 0 1 2 3"), 9, "9 0 1 2 3");
        QString message = files.refusal(ascii);
        QVERIFY2(message.contains("line 14, face 0 announces a list of 9 values and then gives "
                                  "4 on its line"),
                 qPrintable(message));
        std::string binary = square("binary_big_endian", "float");
        // The count is the face's first byte, after 4 vertices of 12 bytes.
        const std::size_t face = binary.find("end_header\n") + 11 + 48;
        binary[face] = char(200);
        message = files.refusal(binary);
        QVERIFY2(message.contains("face 0 (at byte " + QString::number(face) +
                                  "): its list 'vertex_indices' announces 200 values of 4 bytes, "
                                  "and 16 bytes of data are left"),
                 qPrintable(message));
    }

    void anIndexOutOfRangeIsRefused() {
        PlyFiles files;
        std::string ascii = square("ascii", "float");
        ascii.replace(ascii.rfind("4 0 1 2 3"), 9, "4 0 1 2 4");
        const QString message = files.refusal(ascii);
        QVERIFY2(message.contains("line 14, face 0: corner 3 is vertex 4, and the file has 4 "
                                  "vertices (0 to 3)"),
                 qPrintable(message));
        std::string negative = square("binary_little_endian", "float");
        negative.replace(negative.size() - 4, 4, std::string(4, char(0xff)));
        const QString below = files.refusal(negative);
        QVERIFY2(below.contains("corner 3 is vertex -1, and the file has 4 vertices"),
                 qPrintable(below));
    }

    // A binary file cut short: in a list's count, in a list, in the vertices.
    void aTruncatedBinaryFileIsRefused() {
        PlyFiles files;
        std::vector<Item> items;
        for (const Vec3& p : kSquare)
            items.push_back({{"float", p.x()}, {"float", p.y()}, {"float", p.z()}});
        items.push_back({{"uint", 4}, {"int", 0}, {"int", 1}, {"int", 2}, {"int", 3}});
        items.push_back({{"ushort", 3}});  // half of the second face's count
        QString message = files.refusal(
            plyFile("binary_little_endian",
                    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 2\nproperty list uint int vertex_indices\n",
                    items));
        QVERIFY2(message.contains("the data ends in face 1 of the 2 that the PLY header declares "
                                  "(face 1 (at byte "),
                 qPrintable(message));
        QVERIFY2(message.contains("reading 'vertex_indices')"), qPrintable(message));

        const std::string whole = square("binary_little_endian", "float");
        message = files.refusal(whole.substr(0, whole.size() - 3));
        QVERIFY2(message.contains("face 0 (at byte ") &&
                     message.contains("its list 'vertex_indices' announces 4 values of 4 bytes, "
                                      "and 13 bytes of data are left"),
                 qPrintable(message));
        const std::size_t data = whole.find("end_header\n") + 11;
        message = files.refusal(whole.substr(0, data + 30));
        QVERIFY2(message.contains("element 'vertex' (PLY header line 3) declares 4 items, and "
                                  "the 30 bytes of data left hold at most 2"),
                 qPrintable(message));
    }

    void aNonFiniteVertexIsRefusedWithItsNumber() {
        PlyFiles files;
        std::string ascii = square("ascii", "float");
        ascii.replace(ascii.find("2 3 1"), 5, "2 inf 1");
        const QString message = files.refusal(ascii);
        QVERIFY2(message.contains("line 12, vertex 2: the position (2, inf, 1) is not finite"),
                 qPrintable(message));
        // A double beyond float's range is no finite position either.
        std::string large = square("ascii", "double");
        large.replace(large.find("2 3 1"), 5, "2 1e300 1");
        const QString beyond = files.refusal(large);
        QVERIFY2(beyond.contains("line 12, vertex 2: the position (2, inf, 1) is not finite"),
                 qPrintable(beyond));
    }

    // Numbers are the whole word, in their type's range.
    void numbersAreParsedStrictly() {
        PlyFiles files;
        std::string fraction = square("ascii", "float");
        fraction.replace(fraction.rfind("4 0 1 2 3"), 9, "4 0 1.5 2 3");
        QString message = files.refusal(fraction);
        QVERIFY2(message.contains("line 14, face 0: '1.5' is not of type int (an integer from "
                                  "-2147483648 to 2147483647), for its list 'vertex_indices'"),
                 qPrintable(message));
        std::string junk = square("ascii", "float");
        junk.replace(junk.find("2 0 1"), 5, "2x 0 1");
        message = files.refusal(junk);
        QVERIFY2(message.contains("line 11, vertex 1: '2x' is not of type float"),
                 qPrintable(message));
        std::string wide = square("ascii", "uchar");
        wide.replace(wide.find("2 3 1"), 5, "2 300 1");
        message = files.refusal(wide);
        QVERIFY2(message.contains("'300' is not of type uchar (an integer from 0 to 255), for 'y'"),
                 qPrintable(message));
        std::string extra = square("ascii", "float");
        extra.replace(extra.find("2 3 1"), 5, "2 3 1 7");
        message = files.refusal(extra);
        QVERIFY2(message.contains("line 12, vertex 2: the line has 1 value(s) more than the "
                                  "element's properties take (x, y, z)"),
                 qPrintable(message));
    }

    void headerProblemsAreRefused() {
        PlyFiles files;
        const std::string good = square("ascii", "float");
        auto with = [&](const std::string& from, const std::string& to) {
            std::string bytes = good;
            bytes.replace(bytes.find(from), from.size(), to);
            return files.refusal(bytes);
        };
        QString message = with("property float z\n", "");
        QVERIFY2(message.contains("element 'vertex' has no property 'z' (a vertex needs x, y "
                                  "and z)"),
                 qPrintable(message));
        message = with("property float y", "property quad y");
        QVERIFY2(message.contains("PLY header line 5: unknown type 'quad'"), qPrintable(message));
        message = with("vertex_indices", "corners");
        QVERIFY2(message.contains("element 'face' has no `property list ... vertex_indices`"),
                 qPrintable(message));
        message = with("end_header\n", "");
        QVERIFY2(message.contains("the PLY header has no `end_header` line"), qPrintable(message));
    }
};

QTEST_GUILESS_MAIN(TestPlyReader)
#include "test_ply_reader.moc"
