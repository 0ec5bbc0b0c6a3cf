// The grid generator and the mass modes, checked against counts, lengths and masses worked
// out by hand for a small grid.
//
// The reference grid has 3 rows and 4 columns (12 vertices, 2 x 3 = 6 quads):
//
//     row 0:   0 ---- 1 ---- 2 ---- 3        vertex (r, c) = 4 r + c
//              |  \   |  \   |  \   |        each quad (a b / c d) is split along a-d
//     row 1:   4 ---- 5 ---- 6 ---- 7        into (a, c, d) and (a, d, b)
//              |  \   |  \   |  \   |
//     row 2:   8 ---- 9 ---- 10 --- 11
//
// Width 3 m over 3 column steps and height 2 m over 2 row steps: dx = dy = 1 m.

#include <weft/ClothBuilder.h>

#include <Eigen/Geometry>
#include <QtTest>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

using namespace weft;

namespace {

GridSpec referenceGrid(GridSpec::Plane plane = GridSpec::Plane::XY) {
    GridSpec grid;
    grid.rows = 3;
    grid.cols = 4;
    grid.width = 3;
    grid.height = 2;
    grid.origin = Vec3d(0.5, 2, -1);
    grid.plane = plane;
    return grid;
}

ClothSpec gridSpec(const GridSpec& grid) {
    ClothSpec spec;
    spec.grid = grid;
    spec.structural = {true, 1000, 0.5};
    spec.shear = {true, 500, 0.25};
    spec.bend = {true, 50, 0.125};
    return spec;
}

std::size_t countKind(const Cloth& cloth, SpringKind kind) {
    std::size_t n = 0;
    for (SpringKind k : cloth.springs.kind) n += k == kind;
    return n;
}

bool near(double a, double b, double tolerance = 1e-6) { return std::abs(a - b) <= tolerance; }

}  // namespace

class TestGridBuilder : public QObject {
    Q_OBJECT
private slots:
    void positionsInPlaneXY() {
        const Cloth cloth = buildGridGeometry(referenceGrid());
        QCOMPARE(cloth.particleCount(), std::size_t(12));
        QCOMPARE(cloth.gridRows, 3);
        QCOMPARE(cloth.gridCols, 4);
        // (r, c) sits at origin + (c * 1, -r * 1, 0) = (0.5 + c, 2 - r, -1).
        QVERIFY(cloth.x[0].isApprox(Vec3(0.5f, 2, -1)));
        QVERIFY(cloth.x[3].isApprox(Vec3(3.5f, 2, -1)));
        QVERIFY(cloth.x[6].isApprox(Vec3(2.5f, 1, -1)));   // (1, 2)
        QVERIFY(cloth.x[8].isApprox(Vec3(0.5f, 0, -1)));   // (2, 0)
        QVERIFY(cloth.x[11].isApprox(Vec3(3.5f, 0, -1)));  // (2, 3)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
                const Vec3 expected(0.5f + c, 2.0f - r, -1.0f);
                QVERIFY((cloth.x[4 * r + c] - expected).norm() < 1e-6f);
            }
        QCOMPARE(cloth.restX, cloth.x);
        for (const Vec3& v : cloth.v) QCOMPARE(v, Vec3::Zero().eval());
    }

    void positionsInPlaneXZ() {
        const Cloth cloth = buildGridGeometry(referenceGrid(GridSpec::Plane::XZ));
        // (r, c) sits at origin + (c * 1, 0, r * 1) = (0.5 + c, 2, -1 + r).
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
                const Vec3 expected(0.5f + c, 2.0f, -1.0f + r);
                QVERIFY((cloth.x[4 * r + c] - expected).norm() < 1e-6f);
            }
        QVERIFY(cloth.x[11].isApprox(Vec3(3.5f, 2, 1)));
    }

    void lastColumnLandsExactlyOnTheEdge() {
        // 49 columns: 48 * (1 / 48.0) is not exactly 1 in floating point, 48 / 48.0 is.
        GridSpec grid;
        grid.rows = 2;
        grid.cols = 49;
        grid.width = 1.7;
        grid.height = 1;
        grid.origin = Vec3d(0, 0, 0);
        const Cloth cloth = buildGridGeometry(grid);
        QCOMPARE(cloth.x[48].x(), Real(1.7));
        QCOMPARE(cloth.uv[48].x(), Real(1));
    }

    void uvCorners() {
        const Cloth cloth = buildGridGeometry(referenceGrid());
        // uv = (c / 3, 1 - r / 2): the top-left corner is (0, 1), the bottom-right (1, 0).
        QCOMPARE(cloth.uv[0], Vec2(0, 1));
        QCOMPARE(cloth.uv[3], Vec2(1, 1));
        QCOMPARE(cloth.uv[8], Vec2(0, 0));
        QCOMPARE(cloth.uv[11], Vec2(1, 0));
        QVERIFY(cloth.uv[5].isApprox(Vec2(1.0f / 3.0f, 0.5f)));  // (1, 1)
    }

    void trianglesAndOrientation() {
        for (auto plane : {GridSpec::Plane::XY, GridSpec::Plane::XZ}) {
            const Cloth cloth = buildGridGeometry(referenceGrid(plane));
            // 2 triangles per quad, (3 - 1) * (4 - 1) = 6 quads.
            QCOMPARE(cloth.triangles.size(), std::size_t(12));
            // Quad (0, 0): a = 0, b = 1, c = 4, d = 5 -> (0, 4, 5) and (0, 5, 1).
            QCOMPARE(cloth.triangles.v[0], (std::array<Index, 3>{0, 4, 5}));
            QCOMPARE(cloth.triangles.v[1], (std::array<Index, 3>{0, 5, 1}));
            // Plane xy: (0,4,5) = (0,0), (0,-1), (1,-1) relative to vertex 0;
            // (0,-1,0) x (1,-1,0) = (0, 0, 1): counter-clockwise seen from +z.
            // Plane xz: (0,0,1) x (1,0,1) = (0, 1, 0): normal +y.
            const Vec3 expected = plane == GridSpec::Plane::XY ? Vec3::UnitZ() : Vec3::UnitY();
            for (const auto& t : cloth.triangles.v) {
                const Vec3 n = (cloth.x[t[1]] - cloth.x[t[0]]).cross(cloth.x[t[2]] - cloth.x[t[0]]);
                // Each triangle is half of a 1 m x 1 m cell: |n| = 2 * area = 1.
                QVERIFY(near(n.norm(), 1.0));
                QVERIFY((n.normalized() - expected).norm() < 1e-6f);
            }
        }
    }

    void springCountsAndLengths() {
        const GridSpec grid = referenceGrid();
        const ClothSpec spec = gridSpec(grid);
        Cloth cloth = buildGridGeometry(grid);
        addGridSprings(cloth, grid, spec);
        // Structural: 3 rows * 3 horizontal + 4 columns * 2 vertical = 9 + 8 = 17.
        // Shear: 2 diagonals * 6 quads = 12.
        // Bend: 3 rows * 2 (c, c+2) + 4 columns * 1 (r, r+2) = 6 + 4 = 10.
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(17));
        QCOMPARE(countKind(cloth, SpringKind::Shear), std::size_t(12));
        QCOMPARE(countKind(cloth, SpringKind::Bend), std::size_t(10));
        QCOMPARE(cloth.springs.size(), std::size_t(39));

        std::set<std::pair<Index, Index>> pairs;
        for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
            const Index i = cloth.springs.i[s], j = cloth.springs.j[s];
            pairs.insert({std::min(i, j), std::max(i, j)});
            const int dr = std::abs(i / 4 - j / 4), dc = std::abs(i % 4 - j % 4);
            const Real rest = cloth.springs.restLength[s];
            switch (cloth.springs.kind[s]) {
            case SpringKind::Structural:
                // Neighbours along a row or a column, dx = dy = 1 m.
                QVERIFY(dr + dc == 1);
                QVERIFY(near(rest, 1.0));
                QCOMPARE(cloth.springs.stiffness[s], Real(1000));
                QCOMPARE(cloth.springs.damping[s], Real(0.5));
                break;
            case SpringKind::Shear:
                // The quad's diagonals: sqrt(1 + 1) = sqrt 2.
                QVERIFY(dr == 1 && dc == 1);
                QVERIFY(near(rest, std::sqrt(2.0)));
                QCOMPARE(cloth.springs.stiffness[s], Real(500));
                QCOMPARE(cloth.springs.damping[s], Real(0.25));
                break;
            case SpringKind::Bend:
                // Skipping one vertex: 2 m along a row or a column.
                QVERIFY((dr == 0 && dc == 2) || (dr == 2 && dc == 0));
                QVERIFY(near(rest, 2.0));
                QCOMPARE(cloth.springs.stiffness[s], Real(50));
                QCOMPARE(cloth.springs.damping[s], Real(0.125));
                break;
            }
        }
        QCOMPARE(pairs.size(), cloth.springs.size());  // no pair twice
        QVERIFY(cloth.checkConsistency().empty());
    }

    void nonSquareCellsKeepAxesApart() {
        // Width 6 m over 3 steps: dx = 2 m; height 2 m over 2 steps: dy = 1 m. A swapped
        // axis would show as horizontal springs of 1 m.
        GridSpec grid = referenceGrid();
        grid.width = 6;
        Cloth cloth = buildGridGeometry(grid);
        addGridSprings(cloth, grid, gridSpec(grid));
        for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
            const Index i = cloth.springs.i[s], j = cloth.springs.j[s];
            const bool sameRow = i / 4 == j / 4;
            const Real rest = cloth.springs.restLength[s];
            switch (cloth.springs.kind[s]) {
            case SpringKind::Structural: QVERIFY(near(rest, sameRow ? 2.0 : 1.0)); break;
            case SpringKind::Shear: QVERIFY(near(rest, std::sqrt(5.0))); break;  // sqrt(4 + 1)
            case SpringKind::Bend: QVERIFY(near(rest, sameRow ? 4.0 : 2.0)); break;
            }
        }
    }

    void disabledClassesGiveNoSprings() {
        const GridSpec grid = referenceGrid();
        ClothSpec spec = gridSpec(grid);
        spec.shear.enabled = false;
        spec.bend.stiffness = 0;  // enabled but without stiffness: nothing to generate
        Cloth cloth = buildGridGeometry(grid);
        addGridSprings(cloth, grid, spec);
        QCOMPARE(cloth.springs.size(), std::size_t(17));
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(17));

        spec.structural.enabled = false;
        spec.shear.enabled = true;
        Cloth shearOnly = buildGridGeometry(grid);
        addGridSprings(shearOnly, grid, spec);
        QCOMPARE(shearOnly.springs.size(), std::size_t(12));
        QCOMPARE(countKind(shearOnly, SpringKind::Shear), std::size_t(12));
    }

    void twoByTwoGridHasNoBendSprings() {
        // Bend springs need three vertices in a row or column.
        GridSpec grid = referenceGrid();
        grid.rows = 2;
        grid.cols = 2;
        Cloth cloth = buildGridGeometry(grid);
        addGridSprings(cloth, grid, gridSpec(grid));
        // Structural 2 * 1 + 2 * 1 = 4, shear 2, bend 0.
        QCOMPARE(countKind(cloth, SpringKind::Structural), std::size_t(4));
        QCOMPARE(countKind(cloth, SpringKind::Shear), std::size_t(2));
        QCOMPARE(countKind(cloth, SpringKind::Bend), std::size_t(0));
    }

    void invalidSizesThrow() {
        auto rejects = [](auto change) {
            GridSpec grid = referenceGrid();
            change(grid);
            try {
                buildGridGeometry(grid);
            } catch (const BuildError& e) {
                return QString(e.what()).contains("grid");
            }
            return false;
        };
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QVERIFY(rejects([](GridSpec& g) { g.rows = 1; }));
        QVERIFY(rejects([](GridSpec& g) { g.cols = 1; }));
        QVERIFY(rejects([](GridSpec& g) { g.rows = 0; }));
        QVERIFY(rejects([](GridSpec& g) { g.cols = -3; }));
        QVERIFY(rejects([](GridSpec& g) { g.width = 0; }));
        QVERIFY(rejects([](GridSpec& g) { g.height = -1; }));
        QVERIFY(rejects([nan](GridSpec& g) { g.width = nan; }));
        QVERIFY(rejects([inf](GridSpec& g) { g.height = inf; }));
        QVERIFY(rejects([](GridSpec& g) { g.rows = g.cols = 100000; }));  // 10^10 particles
        QVERIFY(!rejects([](GridSpec& g) { g.rows = g.cols = 2; }));
    }

    void totalMassSplitByLumpedArea() {
        // On a grid each 1 m^2 quad gives 1/4 m^2 to each of its four corners:
        //   interior vertex: 4 quads -> 1 m^2; edge vertex (not a corner): 2 quads -> 1/2 m^2;
        //   corner: 1 quad -> 1/4 m^2, the same for all four corners.
        // Sum: 2 interior * 1 + 6 edge * 1/2 + 4 * 1/4 = 6 m^2 = 3 m x 2 m. With 12 kg the
        // cloth weighs 2 kg/m^2: interior 2 kg, edge 1 kg, corners 1/2 kg.
        const GridSpec grid = referenceGrid();
        Cloth cloth = buildGridGeometry(grid);
        MassSpec mass;
        mass.mode = MassSpec::Mode::Total;
        mass.value = 12;
        assignMasses(cloth, mass);
        const double expected[12] = {0.5, 1, 1, 0.5,  //
                                     1,   2, 2, 1,    //
                                     0.5, 1, 1, 0.5};
        double sum = 0;
        for (int p = 0; p < 12; ++p) {
            QVERIFY2(near(cloth.mass[p], expected[p]), qPrintable(QString::number(p)));
            QVERIFY(near(cloth.invMass[p], 1.0 / expected[p], 1e-5));
            sum += cloth.mass[p];
        }
        QVERIFY(near(sum, 12.0, 1e-5));
        // A corner weighs a quarter of an interior vertex.
        QVERIFY(near(cloth.mass[0], cloth.mass[5] / 4));
    }

    void densityMasses() {
        // 0.5 kg/m^2 times the lumped areas above: interior 0.5, edge 0.25, corners 0.125.
        Cloth cloth = buildGridGeometry(referenceGrid());
        MassSpec mass;
        mass.mode = MassSpec::Mode::Density;
        mass.value = 0.5;
        assignMasses(cloth, mass);
        QVERIFY(near(cloth.mass[5], 0.5));
        QVERIFY(near(cloth.mass[6], 0.5));
        QVERIFY(near(cloth.mass[1], 0.25));
        QVERIFY(near(cloth.mass[4], 0.25));
        QVERIFY(near(cloth.mass[0], 0.125));
        QVERIFY(near(cloth.mass[3], 0.125));
        QVERIFY(near(cloth.mass[11], 0.125));
        double sum = 0;
        for (Real m : cloth.mass) sum += m;
        QVERIFY(near(sum, 0.5 * 6, 1e-5));  // density * 6 m^2
    }

    void perVertexMasses() {
        Cloth cloth = buildGridGeometry(referenceGrid());
        MassSpec mass;
        mass.mode = MassSpec::Mode::PerVertex;
        mass.value = 0.25;
        assignMasses(cloth, mass);
        for (std::size_t p = 0; p < 12; ++p) {
            QCOMPARE(cloth.mass[p], Real(0.25));
            QCOMPARE(cloth.invMass[p], Real(4));
        }
        for (int p = 0; p < 12; ++p) mass.perVertex.push_back(0.5 * (p + 1));
        assignMasses(cloth, mass);
        for (int p = 0; p < 12; ++p) {
            QCOMPARE(cloth.mass[p], Real(0.5 * (p + 1)));
            QVERIFY(near(cloth.invMass[p], 2.0 / (p + 1)));
        }
    }

    void orphanVertexGetsTheMeanMass() {
        // The 12 grid vertices hold 6 m^2, a mean of 1/2 m^2; an extra particle on no
        // triangle gets that mean, so the cloth counts 6.5 m^2. 13 kg over 6.5 m^2 is
        // 2 kg/m^2: the orphan weighs 1 kg. With a particle beyond its rows and columns the
        // cloth is no plain grid, so the triangle rule lumps it: each triangle (1/2 m^2) gives
        // 1/6 m^2 to each corner; the top-left vertex is on two triangles (the a-d diagonal
        // layout), 1/3 m^2 -> 2/3 kg; an interior vertex is on six, 1 m^2 -> 2 kg.
        Cloth cloth = buildGridGeometry(referenceGrid());
        cloth.addParticle(Vec3(10, 10, 10), 1);
        MassSpec mass;
        mass.value = 13;
        assignMasses(cloth, mass);
        QVERIFY(near(cloth.mass[12], 1.0));
        QVERIFY(near(cloth.mass[5], 2.0));
        QVERIFY(near(cloth.mass[0], 2.0 / 3));
        double sum = 0;
        for (Real m : cloth.mass) sum += m;
        QVERIFY(near(sum, 13.0, 1e-5));
    }

    void clothWithoutTriangles() {
        // Total mass without any area: an even split, 3 kg / 3 particles.
        Cloth cloth;
        for (int p = 0; p < 3; ++p) cloth.addParticle(Vec3(Real(p), 0, 0), 7);
        MassSpec mass;
        mass.value = 3;
        assignMasses(cloth, mass);
        for (Real m : cloth.mass) QCOMPARE(m, Real(1));
        for (Real w : cloth.invMass) QCOMPARE(w, Real(1));
        // Density has nothing to weigh.
        mass.mode = MassSpec::Mode::Density;
        QVERIFY_THROWS_EXCEPTION(BuildError, assignMasses(cloth, mass));
    }

    void invalidMassesThrow() {
        Cloth cloth = buildGridGeometry(referenceGrid());
        auto rejects = [&](MassSpec mass) {
            try {
                assignMasses(cloth, mass);
            } catch (const BuildError&) {
                return true;
            }
            return false;
        };
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(rejects({MassSpec::Mode::Total, 0, {}}));
        QVERIFY(rejects({MassSpec::Mode::Total, -1, {}}));
        QVERIFY(rejects({MassSpec::Mode::Total, nan, {}}));
        QVERIFY(rejects({MassSpec::Mode::Density, 0, {}}));
        QVERIFY(rejects({MassSpec::Mode::PerVertex, -2, {}}));
        QVERIFY(rejects({MassSpec::Mode::PerVertex, 1, std::vector<double>(11, 1.0)}));  // 11 != 12
        std::vector<double> withZero(12, 1.0);
        withZero[7] = 0;
        QVERIFY(rejects({MassSpec::Mode::PerVertex, 1, withZero}));
        std::vector<double> withNan(12, 1.0);
        withNan[2] = nan;
        QVERIFY(rejects({MassSpec::Mode::PerVertex, 1, withNan}));
        // 1e300 kg does not fit a float.
        QVERIFY(rejects({MassSpec::Mode::PerVertex, 1, std::vector<double>(12, 1e300)}));
        QVERIFY(!rejects({MassSpec::Mode::PerVertex, 1, std::vector<double>(12, 1.0)}));
    }

    void buildClothFromGrid() {
        ClothSpec spec = gridSpec(referenceGrid());
        spec.mass.value = 12;
        const Cloth cloth = buildCloth(spec, {});
        QCOMPARE(cloth.particleCount(), std::size_t(12));
        QCOMPARE(cloth.springs.size(), std::size_t(17 + 12 + 10));
        QVERIFY(near(cloth.mass[5], 2.0));
        QVERIFY(cloth.checkConsistency().empty());
    }

    void buildClothNeedsExactlyOneSource() {
        ClothSpec neither;
        QVERIFY_THROWS_EXCEPTION(BuildError, buildCloth(neither, {}));
        ClothSpec both = gridSpec(referenceGrid());
        both.mesh = "square.obj";
        QVERIFY_THROWS_EXCEPTION(BuildError, buildCloth(both, {}));
    }

    void buildClothRejectsBadSpringClasses() {
        ClothSpec spec = gridSpec(referenceGrid());
        spec.shear.stiffness = -1;
        try {
            buildCloth(spec, {});
            QFAIL("negative stiffness accepted");
        } catch (const BuildError& e) {
            QVERIFY(QString(e.what()).contains("shear.stiffness"));
        }
        spec = gridSpec(referenceGrid());
        spec.bend.damping = std::numeric_limits<double>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(BuildError, buildCloth(spec, {}));
    }
};

QTEST_GUILESS_MAIN(TestGridBuilder)
#include "test_grid_builder.moc"
