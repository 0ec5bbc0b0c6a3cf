// The cloth arrays: swap-removal of springs and triangles, tearing counts, strain, vertex
// normals and the consistency check.

#include <weft/ClothBuilder.h>

#include <Eigen/Geometry>
#include <QtTest>
#include <cmath>

using namespace weft;

namespace {

// Four particles on the x axis at 0, 1, 2, 3 m.
Cloth lineOfFour() {
    Cloth cloth;
    for (int p = 0; p < 4; ++p) cloth.addParticle(Vec3(Real(p), 0, 0), 1);
    return cloth;
}

GridSpec flatGrid(GridSpec::Plane plane) {
    GridSpec grid;
    grid.rows = 4;
    grid.cols = 5;
    grid.width = 2;
    grid.height = 1.5;
    grid.plane = plane;
    return grid;
}

}  // namespace

class TestCloth : public QObject {
    Q_OBJECT
private slots:
    void springRemovalSwapsTheLastIntoTheHole() {
        SpringArrays springs;
        // Spring s joins (s, s + 1) with rest 10 + s, stiffness 100 + s, damping s / 10.
        for (int s = 0; s < 4; ++s)
            springs.add(s, s + 1, Real(10 + s), Real(100 + s), Real(s) / 10,
                        s % 2 ? SpringKind::Bend : SpringKind::Shear);
        springs.remove(1);
        QCOMPARE(springs.size(), std::size_t(3));
        // Entry 1 is now the former last spring (3); 0 and 2 are untouched.
        const Index expectedI[3] = {0, 3, 2};
        for (int s = 0; s < 3; ++s) {
            const int was = expectedI[s];
            QCOMPARE(springs.i[s], Index(was));
            QCOMPARE(springs.j[s], Index(was + 1));
            QCOMPARE(springs.restLength[s], Real(10 + was));
            QCOMPARE(springs.stiffness[s], Real(100 + was));
            QCOMPARE(springs.damping[s], Real(was) / 10);
            QCOMPARE(springs.kind[s], was % 2 ? SpringKind::Bend : SpringKind::Shear);
        }
        // Removing the last one only shortens the arrays.
        springs.remove(2);
        QCOMPARE(springs.size(), std::size_t(2));
        QCOMPARE(springs.i[0], Index(0));
        QCOMPARE(springs.i[1], Index(3));
        QCOMPARE(springs.kind.size(), std::size_t(2));
        QCOMPARE(springs.damping.size(), std::size_t(2));
        springs.remove(0);
        springs.remove(0);
        QVERIFY(springs.empty());
    }

    void triangleRemovalSwapsTheLastIntoTheHole() {
        TriangleArrays triangles;
        triangles.add(0, 1, 2);
        triangles.add(1, 2, 3);
        triangles.add(2, 3, 4);
        triangles.add(3, 4, 5);
        triangles.remove(0);
        QCOMPARE(triangles.size(), std::size_t(3));
        QCOMPARE(triangles.v[0], (std::array<Index, 3>{3, 4, 5}));
        QCOMPARE(triangles.v[1], (std::array<Index, 3>{1, 2, 3}));
        QCOMPARE(triangles.v[2], (std::array<Index, 3>{2, 3, 4}));
        triangles.remove(2);
        QCOMPARE(triangles.size(), std::size_t(2));
        QCOMPARE(triangles.v[1], (std::array<Index, 3>{1, 2, 3}));
    }

    void removeSpringCountsTornSprings() {
        Cloth cloth = lineOfFour();
        cloth.springs.add(0, 1, 1, 10, 0, SpringKind::Structural);
        cloth.springs.add(1, 2, 1, 10, 0, SpringKind::Structural);
        cloth.springs.add(2, 3, 1, 10, 0, SpringKind::Structural);
        QCOMPARE(cloth.removedSprings, std::size_t(0));
        cloth.removeSpring(0);
        QCOMPARE(cloth.removedSprings, std::size_t(1));
        QCOMPARE(cloth.springs.size(), std::size_t(2));
        QCOMPARE(cloth.springs.i[0], Index(2));  // the last spring moved into slot 0
        cloth.removeSpring(1);
        QCOMPARE(cloth.removedSprings, std::size_t(2));
        QCOMPARE(cloth.springs.size(), std::size_t(1));
    }

    void strainIsRelativeStretch() {
        Cloth cloth = lineOfFour();
        cloth.springs.add(0, 3, 2, 10, 0, SpringKind::Structural);  // 3 m long, rest 2 m
        cloth.springs.add(1, 2, 2, 10, 0, SpringKind::Structural);  // 1 m long, rest 2 m
        cloth.springs.add(0, 2, 2, 10, 0, SpringKind::Structural);  // 2 m long, rest 2 m
        QCOMPARE(cloth.strain(0), Real(0.5));                       // 3 / 2 - 1
        QCOMPARE(cloth.strain(1), Real(-0.5));                      // 1 / 2 - 1
        QCOMPARE(cloth.strain(2), Real(0));
        // Strain follows the current positions, not the rest positions.
        cloth.x[3] = Vec3(0, 4, 0);
        QCOMPARE(cloth.strain(0), Real(1));  // |(0,4,0)| / 2 - 1
    }

    void flatGridNormals() {
        // A grid in plane xy is counter-clockwise seen from +z; in plane xz its normal is +y.
        const Cloth xy = buildGridGeometry(flatGrid(GridSpec::Plane::XY));
        for (const Vec3& n : vertexNormals(xy)) QVERIFY((n - Vec3::UnitZ()).norm() < 1e-6f);
        const Cloth xz = buildGridGeometry(flatGrid(GridSpec::Plane::XZ));
        for (const Vec3& n : vertexNormals(xz)) QVERIFY((n - Vec3::UnitY()).norm() < 1e-6f);
    }

    void normalsWeightByArea() {
        // Vertex 0 is shared by a triangle with 1 m legs facing +z (area 1/2) and one with
        // 2 m legs facing +x (area 2): the area-weighted sum is (2, 0, 1/2) -> normalised
        // (4, 0, 1) / sqrt 17. Vertex 5 is on no triangle and gets +z.
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);  // 0
        cloth.addParticle(Vec3(1, 0, 0), 1);  // 1
        cloth.addParticle(Vec3(0, 1, 0), 1);  // 2
        cloth.addParticle(Vec3(0, 2, 0), 1);  // 3
        cloth.addParticle(Vec3(0, 0, 2), 1);  // 4
        cloth.addParticle(Vec3(9, 9, 9), 1);  // 5
        cloth.triangles.add(0, 1, 2);         // (1,0,0) x (0,1,0) = +z, area 1/2
        cloth.triangles.add(0, 3, 4);         // (0,2,0) x (0,0,2) = (4,0,0), area 2
        const auto normals = vertexNormals(cloth);
        const Vec3 expected = Vec3(4, 0, 1) / std::sqrt(Real(17));
        QVERIFY((normals[0] - expected).norm() < 1e-6f);
        QVERIFY((normals[1] - Vec3::UnitZ()).norm() < 1e-6f);
        QVERIFY((normals[3] - Vec3::UnitX()).norm() < 1e-6f);
        QCOMPARE(normals[5], Vec3(Vec3::UnitZ()));
    }

    void consistencyCheck() {
        Cloth cloth = buildGridGeometry(flatGrid(GridSpec::Plane::XY));  // 20 particles
        QVERIFY(cloth.checkConsistency().empty());

        Cloth badSpring = cloth;
        badSpring.springs.add(0, 20, 1, 1, 0, SpringKind::Structural);  // 20 is one past the end
        QVERIFY(QString::fromStdString(badSpring.checkConsistency()).contains("spring"));

        Cloth selfSpring = cloth;
        selfSpring.springs.add(3, 3, 1, 1, 0, SpringKind::Structural);
        QVERIFY(!selfSpring.checkConsistency().empty());

        Cloth badTriangle = cloth;
        badTriangle.triangles.add(0, 1, -1);
        QVERIFY(QString::fromStdString(badTriangle.checkConsistency()).contains("triangle"));

        Cloth badSizes = cloth;
        badSizes.uv.pop_back();
        QVERIFY(!badSizes.checkConsistency().empty());

        Cloth badSpringArrays = cloth;
        badSpringArrays.springs.add(0, 1, 1, 1, 0, SpringKind::Structural);
        badSpringArrays.springs.damping.clear();
        QVERIFY(!badSpringArrays.checkConsistency().empty());
    }
};

QTEST_GUILESS_MAIN(TestCloth)
#include "test_cloth.moc"
