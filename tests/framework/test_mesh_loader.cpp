// Mesh loading (welding, uv seams, errors), the mesh spring rule and buildCloth's authored
// springs, checked on hand-written files whose counts are worked out below.

#include "TestSupport.h"

#include <weft/ClothBuilder.h>

#include <Eigen/Geometry>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <utility>

using namespace weft;
using weft::test::dataPath;

namespace {

std::size_t countKind(const Cloth& cloth, SpringKind kind) {
    std::size_t n = 0;
    for (SpringKind k : cloth.springs.kind) n += k == kind;
    return n;
}

bool near(double a, double b, double tolerance = 1e-6) { return std::abs(a - b) <= tolerance; }

// square_2x2.obj puts grid vertex (r, c) at (c, 2 - r, 0); this finds it among the particles.
Index particleAt(const Cloth& cloth, const Vec3& p) {
    for (std::size_t i = 0; i < cloth.particleCount(); ++i)
        if (cloth.x[i] == p) return Index(i);
    return -1;
}

// Grid name "rc" of a particle of square_2x2.obj, e.g. 12 for row 1, column 2.
int cellName(const Cloth& cloth, Index p) {
    const int row = int(std::lround(2 - cloth.x[p].y())), col = int(std::lround(cloth.x[p].x()));
    return 10 * row + col;
}

// The springs of one kind as unordered pairs of cell names.
std::set<std::pair<int, int>> namedPairs(const Cloth& cloth, SpringKind kind) {
    std::set<std::pair<int, int>> pairs;
    for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
        if (cloth.springs.kind[s] != kind) continue;
        const int a = cellName(cloth, cloth.springs.i[s]), b = cellName(cloth, cloth.springs.j[s]);
        pairs.insert({std::min(a, b), std::max(a, b)});
    }
    return pairs;
}

ClothSpec meshSpec(const std::string& mesh) {
    ClothSpec spec;
    spec.mesh = mesh;
    spec.structural = {true, 1000, 0.5};
    spec.shear = {true, 500, 0.25};
    spec.bend = {true, 50, 0.125};
    return spec;
}

QString buildErrorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const BuildError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

void writeText(const QString& file, const char* text) {
    std::ofstream out(file.toStdString());
    out << text;
}

}  // namespace

class TestMeshLoader : public QObject {
    Q_OBJECT
private slots:
    void squareWeldsToNineParticles() {
        // 24 `v` lines in 4 objects, 9 distinct positions (3 x 3 grid), 8 faces.
        const Cloth cloth = loadMeshGeometry(dataPath("square_2x2.obj"));
        QCOMPARE(cloth.particleCount(), std::size_t(9));
        QCOMPARE(cloth.triangles.size(), std::size_t(8));
        std::set<int> names;
        for (std::size_t p = 0; p < 9; ++p) {
            const Vec3& x = cloth.x[p];
            QCOMPARE(x.z(), Real(0));
            QVERIFY(x.x() >= 0 && x.x() <= 2 && x.y() >= 0 && x.y() <= 2);
            QCOMPARE(x.x(), std::round(x.x()));
            QCOMPARE(x.y(), std::round(x.y()));
            names.insert(cellName(cloth, Index(p)));
        }
        QCOMPARE(names.size(), std::size_t(9));  // every grid position exactly once
        QCOMPARE(cloth.restX, cloth.x);
        // The file's faces turn counter-clockwise seen from +z, each of area 1/2.
        for (const auto& t : cloth.triangles.v) {
            const Vec3 n = (cloth.x[t[1]] - cloth.x[t[0]]).cross(cloth.x[t[2]] - cloth.x[t[0]]);
            QCOMPARE(n, Vec3(0, 0, 1));
        }
        QVERIFY(cloth.checkConsistency().empty());
    }

    void squareSprings() {
        // Name the grid vertices rc (row, column):
        //     00 - 01 - 02
        //     |  \ |  \ |       quads split along (r,c)-(r+1,c+1)
        //     10 - 11 - 12
        //     |  \ |  \ |
        //     20 - 21 - 22
        // Unique edges: 6 horizontal + 6 vertical + 4 diagonals = 16 structural.
        // Interior edges (shared by two triangles): the 4 diagonals and the 4 axis edges that
        // touch 11 (check: 8 triangles * 3 = 24 = 2 * 8 interior + 8 boundary edges).
        // - A diagonal is the longest edge (sqrt 2 > 1) of both its triangles: its opposite
        //   corners form the quad's other diagonal, a shear spring:
        //   01-10, 02-11, 11-20, 12-21, each sqrt 2 long.
        // - An axis edge is not the longest: its opposite corners form a bend spring.
        //   10-11 lies in (00,10,11) and (10,21,11) -> 00-21;
        //   11-12 lies in (01,11,12) and (11,22,12) -> 01-22;
        //   01-11 lies in (00,11,01) and (01,11,12) -> 00-12;
        //   11-21 lies in (10,21,11) and (11,21,22) -> 10-22;
        //   each a knight's move, sqrt(1 + 4) = sqrt 5 long.
        Cloth cloth = loadMeshGeometry(dataPath("square_2x2.obj"));
        addMeshSprings(cloth, meshSpec("square_2x2.obj"));
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(16));
        QCOMPARE(countKind(cloth, SpringKind::Shear), std::size_t(4));
        QCOMPARE(countKind(cloth, SpringKind::Bend), std::size_t(4));
        QCOMPARE(cloth.springs.size(), std::size_t(24));

        const std::set<std::pair<int, int>> shear{{1, 10}, {2, 11}, {11, 20}, {12, 21}};
        const std::set<std::pair<int, int>> bend{{0, 21}, {1, 22}, {0, 12}, {10, 22}};
        QCOMPARE(namedPairs(cloth, SpringKind::Shear), shear);
        QCOMPARE(namedPairs(cloth, SpringKind::Bend), bend);
        const auto structural = namedPairs(cloth, SpringKind::Structural);
        QCOMPARE(structural.size(), std::size_t(16));  // no edge twice
        QVERIFY(structural.count({0, 1}) && structural.count({0, 11}));
        QVERIFY(structural.count({21, 22}) && structural.count({2, 12}));

        int unit = 0, diagonal = 0;
        for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
            const Real rest = cloth.springs.restLength[s];
            switch (cloth.springs.kind[s]) {
            case SpringKind::Structural:
                unit += near(rest, 1.0);
                diagonal += near(rest, std::sqrt(2.0));
                QCOMPARE(cloth.springs.stiffness[s], Real(1000));
                QCOMPARE(cloth.springs.damping[s], Real(0.5));
                break;
            case SpringKind::Shear:
                QVERIFY(near(rest, std::sqrt(2.0)));
                QCOMPARE(cloth.springs.stiffness[s], Real(500));
                QCOMPARE(cloth.springs.damping[s], Real(0.25));
                break;
            case SpringKind::Bend:
                QVERIFY(near(rest, std::sqrt(5.0)));
                QCOMPARE(cloth.springs.stiffness[s], Real(50));
                QCOMPARE(cloth.springs.damping[s], Real(0.125));
                break;
            }
        }
        QCOMPARE(unit, 12);
        QCOMPARE(diagonal, 4);
    }

    void springOrderIsDeterministic() {
        Cloth first = loadMeshGeometry(dataPath("square_2x2.obj"));
        Cloth second = loadMeshGeometry(dataPath("square_2x2.obj"));
        addMeshSprings(first, meshSpec(""));
        addMeshSprings(second, meshSpec(""));
        QCOMPARE(first.x, second.x);
        QCOMPARE(first.springs.i, second.springs.i);
        QCOMPARE(first.springs.j, second.springs.j);
        QCOMPARE(first.springs.kind, second.springs.kind);
    }

    void disabledMeshClasses() {
        Cloth cloth = loadMeshGeometry(dataPath("square_2x2.obj"));
        ClothSpec spec = meshSpec("");
        spec.structural.enabled = false;
        spec.bend.stiffness = 0;
        addMeshSprings(cloth, spec);
        // Only the 4 shear springs; no edge turns into a shear or bend spring because its
        // own class is off.
        QCOMPARE(cloth.springs.size(), std::size_t(4));
        QCOMPARE(countKind(cloth, SpringKind::Shear), std::size_t(4));
    }

    void uvSeamWelds() {
        // Two quads, one object each, 8 `v` lines for 6 positions; the edge x = 1 carries
        // u = 0.5 on the left and u = 0.55 on the right.
        Cloth cloth = loadMeshGeometry(dataPath("uv_seam.obj"));
        QCOMPARE(cloth.particleCount(), std::size_t(6));
        QCOMPARE(cloth.triangles.size(), std::size_t(4));
        const Index bottom = particleAt(cloth, Vec3(1, 0, 0));
        const Index top = particleAt(cloth, Vec3(1, 1, 0));
        QVERIFY(bottom >= 0 && top >= 0);
        // The left object comes first in the file: its uv wins.
        QCOMPARE(cloth.uv[bottom], Vec2(0.5f, 0));
        QCOMPARE(cloth.uv[top], Vec2(0.5f, 1));
        QCOMPARE(cloth.uv[particleAt(cloth, Vec3(0, 1, 0))], Vec2(0, 1));
        QCOMPARE(cloth.uv[particleAt(cloth, Vec3(2, 0, 0))], Vec2(1, 0));

        // Edges: 5 per quad (4 sides and a diagonal) with the seam edge shared: 9.
        // Interior edges: the two diagonals (shear 10-01 on the left, 20-11 on the right,
        // naming (x, y)) and the seam edge, which lies in (00,10,11) and (10,21,11) and is
        // not their longest edge: one bend spring 00-21, sqrt 5, across the seam.
        addMeshSprings(cloth, meshSpec(""));
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(9));
        QCOMPARE(countKind(cloth, SpringKind::Shear), std::size_t(2));
        QCOMPARE(countKind(cloth, SpringKind::Bend), std::size_t(1));
        for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
            if (cloth.springs.kind[s] != SpringKind::Bend) continue;
            const Vec3 a = cloth.x[cloth.springs.i[s]], b = cloth.x[cloth.springs.j[s]];
            QVERIFY((a == Vec3(0, 0, 0) && b == Vec3(2, 1, 0)) ||
                    (b == Vec3(0, 0, 0) && a == Vec3(2, 1, 0)));
            QVERIFY(near(cloth.springs.restLength[s], std::sqrt(5.0)));
        }
    }

    void degenerateTrianglesAreDropped() {
        // One real triangle and one whose two last corners are distinct `v` lines at the
        // same position: the second has no area and its lone corner (5, 5, 0) is no particle.
        QTemporaryDir dir;
        const QString file = dir.filePath("degenerate.obj");
        writeText(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 0\nv 5 5 0\n"
                        "f 1 2 3\nf 2 4 5\n");
        const Cloth cloth = loadMeshGeometry(file.toStdString());
        QCOMPARE(cloth.particleCount(), std::size_t(3));
        QCOMPARE(cloth.triangles.size(), std::size_t(1));
        QCOMPARE(particleAt(cloth, Vec3(5, 5, 0)), Index(-1));
    }

    // A triangle, the same corners again the same way round, then the other way round, then
    // rotated (the same way round as the first): a cloth keeps one triangle, a solid keeps
    // the first and the reversed one (the face two touching parts share).
    void repeatedTrianglesAreDroppedOrKeptReversed() {
        QTemporaryDir dir;
        const QString file = dir.filePath("repeated.obj");
        writeText(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\nf 1 3 2\nf 2 3 1\n");
        BuildNotes notes;
        const Cloth cloth = loadMeshGeometry(file.toStdString(), &notes);
        QCOMPARE(cloth.triangles.size(), std::size_t(1));
        QCOMPARE(notes.size(), std::size_t(1));
        QVERIFY(QString::fromStdString(notes[0]).contains("dropped 3 triangles"));
        notes.clear();
        const Cloth solid =
            loadMeshGeometry(file.toStdString(), &notes, RepeatedTriangles::KeepReversed);
        QCOMPARE(solid.triangles.size(), std::size_t(2));
        const auto& first = solid.triangles.v[0];
        const auto& second = solid.triangles.v[1];
        QCOMPARE(first[0], second[0]);
        QCOMPARE(first[1], second[2]);
        QCOMPARE(first[2], second[1]);
        QCOMPARE(notes.size(), std::size_t(1));
        QVERIFY(QString::fromStdString(notes[0]).contains("dropped 2 triangles"));
        QVERIFY(QString::fromStdString(notes[0]).contains("wound the same way round"));
    }

    void anAsciiStlWelds() {
        // ASCII STL repeats every corner per facet; a unit square of two facets welds to
        // 4 particles with 5 edges (4 sides + diagonal) and one shear spring.
        QTemporaryDir dir;
        const QString file = dir.filePath("square.stl");
        writeText(file, "solid square\n"
                        " facet normal 0 0 1\n  outer loop\n"
                        "   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
                        "  endloop\n endfacet\n"
                        " facet normal 0 0 1\n  outer loop\n"
                        "   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n"
                        "  endloop\n endfacet\n"
                        "endsolid square\n");
        Cloth cloth = loadMeshGeometry(file.toStdString());
        QCOMPARE(cloth.particleCount(), std::size_t(4));
        QCOMPARE(cloth.triangles.size(), std::size_t(2));
        addMeshSprings(cloth, meshSpec(""));
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(5));
        QCOMPARE(countKind(cloth, SpringKind::Shear), std::size_t(1));
        QCOMPARE(countKind(cloth, SpringKind::Bend), std::size_t(0));
    }

    void equilateralNeighboursGiveBend() {
        // Two equilateral triangles sharing an edge form a rhombus; the shared edge ties
        // with the others, so it is no quad diagonal and the cross spring is a bend spring,
        // sqrt 3 long for unit sides.
        Cloth cloth;
        const Real h = Real(std::sqrt(3.0) / 2);
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(1, 0, 0), 1);
        cloth.addParticle(Vec3(0.5f, h, 0), 1);
        cloth.addParticle(Vec3(0.5f, -h, 0), 1);
        cloth.triangles.add(0, 1, 2);
        cloth.triangles.add(1, 0, 3);
        addMeshSprings(cloth, meshSpec(""));
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(5));
        QCOMPARE(countKind(cloth, SpringKind::Shear), std::size_t(0));
        QCOMPARE(countKind(cloth, SpringKind::Bend), std::size_t(1));
        QVERIFY(near(cloth.springs.restLength.back(), std::sqrt(3.0), 1e-5));
    }

    void crossSpringOnAnEdgeStaysStructural() {
        // A tetrahedron: across edge (0, 1) the opposite corners 2 and 3 are joined by an
        // edge already, and so for every edge. 6 structural springs and nothing else.
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(1, 0, 0), 1);
        cloth.addParticle(Vec3(0, 1, 0), 1);
        cloth.addParticle(Vec3(0, 0, 1), 1);
        cloth.triangles.add(0, 2, 1);
        cloth.triangles.add(0, 1, 3);
        cloth.triangles.add(1, 2, 3);
        cloth.triangles.add(0, 3, 2);
        addMeshSprings(cloth, meshSpec(""));
        QCOMPARE(cloth.springs.size(), std::size_t(6));
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(6));
    }

    void loaderErrorsNameTheFile() {
        const QString missing =
            buildErrorOf([] { loadMeshGeometry(dataPath("does_not_exist.obj")); });
        QVERIFY2(missing.contains("does_not_exist.obj"), qPrintable(missing));
        const QString empty = buildErrorOf([] { loadMeshGeometry(dataPath("no_faces.obj")); });
        QVERIFY2(empty.contains("no_faces.obj"), qPrintable(empty));
        QVERIFY2(empty.contains("no triangles"), qPrintable(empty));
        const QString corrupt = buildErrorOf([] { loadMeshGeometry(dataPath("corrupt.obj")); });
        QVERIFY2(corrupt.contains("corrupt.obj"), qPrintable(corrupt));
        // A directory is no mesh file either.
        const QString folder = buildErrorOf([] { loadMeshGeometry(dataPath("")); });
        QVERIFY(!folder.isEmpty());
    }

    void buildClothResolvesRelativeMeshPaths() {
        ClothSpec spec = meshSpec("square_2x2.obj");
        spec.mass.value = 8;
        const Cloth cloth = buildCloth(spec, WEFT_TEST_DATA_DIR);
        QCOMPARE(cloth.particleCount(), std::size_t(9));
        QCOMPARE(cloth.springs.size(), std::size_t(24));
        // 8 kg over 4 m^2: the centre 11 lies on 6 triangles of 1/2 m^2 -> 1 m^2 -> 2 kg.
        double sum = 0;
        for (Real m : cloth.mass) sum += m;
        QVERIFY(near(sum, 8.0, 1e-5));
        QVERIFY(near(cloth.mass[particleAt(cloth, Vec3(1, 1, 0))], 2.0));
        // Relative to a folder without the file: an error naming the file.
        const QString error = buildErrorOf([&] { buildCloth(spec, WEFT_SOURCE_DIR); });
        QVERIFY2(error.contains("square_2x2.obj"), qPrintable(error));
    }

    void authoredSprings() {
        ClothSpec spec = meshSpec("square_2x2.obj");
        spec.springList = {{0, 5, 123, 0.7, 0.2}, {8, 1, 50, 1.5, 0}};
        const Cloth cloth = buildCloth(spec, WEFT_TEST_DATA_DIR);
        // 24 generated + 2 authored, appended in list order with the scene's own values.
        QCOMPARE(cloth.springs.size(), std::size_t(26));
        QCOMPARE(cloth.springs.i[24], Index(0));
        QCOMPARE(cloth.springs.j[24], Index(5));
        QCOMPARE(cloth.springs.stiffness[24], Real(123));
        QCOMPARE(cloth.springs.restLength[24], Real(0.7));
        QCOMPARE(cloth.springs.damping[24], Real(0.2));
        QCOMPARE(cloth.springs.i[25], Index(8));
        QCOMPARE(cloth.springs.j[25], Index(1));
        QCOMPARE(cloth.springs.restLength[25], Real(1.5));
        QCOMPARE(cloth.springs.damping[25], Real(0));

        // The seed's way: no generated classes, only the file's springs.
        spec.structural.enabled = spec.shear.enabled = spec.bend.enabled = false;
        const Cloth authoredOnly = buildCloth(spec, WEFT_TEST_DATA_DIR);
        QCOMPARE(authoredOnly.springs.size(), std::size_t(2));
    }

    void authoredSpringErrorsNameTheEntry() {
        auto errorFor = [](AuthoredSpring bad) {
            ClothSpec spec = meshSpec("square_2x2.obj");
            spec.springList = {{0, 1, 10, 1, 0}, bad};
            return buildErrorOf([&] { buildCloth(spec, WEFT_TEST_DATA_DIR); });
        };
        // 9 particles: index 9 is one past the end.
        const QString range = errorFor({2, 9, 10, 1, 0});
        QVERIFY2(range.contains("entry 1") && range.contains("9"), qPrintable(range));
        QVERIFY(errorFor({-1, 2, 10, 1, 0}).contains("entry 1"));
        QVERIFY(errorFor({3, 3, 10, 1, 0}).contains("distinct"));
        QVERIFY(errorFor({0, 2, -1, 1, 0}).contains("stiffness"));
        QVERIFY(errorFor({0, 2, 10, 0, 0}).contains("rest length"));
        QVERIFY(errorFor({0, 2, 10, std::nan(""), 0}).contains("rest length"));
        QVERIFY(errorFor({0, 2, 10, 1, -0.5}).contains("damping"));
        QVERIFY(errorFor({0, 2, 10, 1, 0}).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestMeshLoader)
#include "test_mesh_loader.moc"
