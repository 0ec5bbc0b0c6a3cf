// The cloth's description through the parameter reflection (ClothParameters.h): the fields'
// defaults are the scene format's documented defaults, a refused value leaves the cloth as it
// was, and `--set cloth.FIELD=VALUE` builds the cloth that the same scene file would.

#include "TestSupport.h"

#include <weft/ClothBuilder.h>
#include <weft/ClothParameters.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <string>

using namespace weft;

namespace {

// Refused with a ParameterError that names the field as cloth.FIELD.
bool refusedNaming(ClothSpec& cloth, const std::string& field, const ParamValue& value) {
    try {
        setClothField(cloth, field, value);
    } catch (const ParameterError& e) {
        return std::string(e.what()).rfind("cloth." + field + ":", 0) == 0;
    }
    return false;
}

}  // namespace

class TestClothParameters : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void defaultsAreTheDocumentedOnes() {
        // docs/scene-format.md, section `cloth`, written out here rather than read from code.
        const ClothSpec cloth;  // `grid: {}` with every key left out
        ClothSpec withGrid;
        withGrid.grid.emplace();
        QCOMPARE(std::get<std::string>(clothFieldValue(withGrid, "source")), std::string("grid"));
        QCOMPARE(std::get<std::int64_t>(clothFieldValue(withGrid, "grid.rows")), 32);
        QCOMPARE(std::get<std::int64_t>(clothFieldValue(withGrid, "grid.cols")), 32);
        QCOMPARE(std::get<double>(clothFieldValue(withGrid, "grid.width")), 2.0);
        QCOMPARE(std::get<double>(clothFieldValue(withGrid, "grid.height")), 2.0);
        QVERIFY(std::get<Vec3d>(clothFieldValue(withGrid, "grid.origin")) == Vec3d(-1, 0, 0));
        QCOMPARE(std::get<std::string>(clothFieldValue(withGrid, "grid.plane")), std::string("xy"));
        QCOMPARE(std::get<std::string>(clothFieldValue(cloth, "mass_mode")), std::string("total"));
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "mass")), 1.0);
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "structural.stiffness")), 1000.0);
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "structural.damping")), 0.5);
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "shear.stiffness")), 500.0);
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "shear.damping")), 0.5);
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "bend.stiffness")), 50.0);
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "bend.damping")), 0.1);
        QCOMPARE(std::get<bool>(clothFieldValue(cloth, "bend.enabled")), true);
        // Each spec's default is the value a default grid cloth has.
        for (const ParamSpec& spec : clothFieldSpecs())
            QVERIFY2(clothFieldValue(withGrid, spec.name) == spec.defaultValue, spec.name.c_str());
    }

    void refusedValuesLeaveTheClothAsItWas() {
        ClothSpec cloth;
        cloth.grid.emplace();
        cloth.grid->rows = 8;
        const ClothSpec before = cloth;
        QVERIFY(refusedNaming(cloth, "grid.rows", std::int64_t{1}));
        QVERIFY(refusedNaming(cloth, "grid.width", 0.0));
        QVERIFY(refusedNaming(cloth, "grid.height", -1.0));
        QVERIFY(refusedNaming(cloth, "mass", 0.0));
        QVERIFY(refusedNaming(cloth, "shear.stiffness", -5.0));
        QVERIFY(refusedNaming(cloth, "grid.plane", std::string("yz")));
        QVERIFY(refusedNaming(cloth, "grid.origin", Vec3d(0, std::nan(""), 0)));
        QVERIFY(refusedNaming(cloth, "structural.enabled", 1.0));
        // A mesh source needs its file first.
        QVERIFY(refusedNaming(cloth, "source", std::string("mesh")));
        QCOMPARE(cloth.grid->rows, before.grid->rows);
        QVERIFY(cloth.mesh.empty());
        try {
            setClothField(cloth, "rows", std::int64_t{4});
            QFAIL("an unknown field was accepted");
        } catch (const ParameterError& e) {
            QVERIFY2(std::string(e.what()).find("grid.rows") != std::string::npos, e.what());
        }
    }

    void sourceFollowsTheMeshFile() {
        ClothSpec cloth;
        cloth.grid.emplace();
        setClothField(cloth, "mesh", std::string("meshes/flag.obj"));
        QVERIFY(!cloth.grid);
        QCOMPARE(std::get<std::string>(clothFieldValue(cloth, "source")), std::string("mesh"));
        setClothField(cloth, "source", std::string("grid"));
        QVERIFY(cloth.grid && cloth.mesh.empty());
        setClothField(cloth, "mesh", std::string("meshes/flag.obj"));
        setClothField(cloth, "mesh", std::string());
        QVERIFY(cloth.grid.has_value());

        cloth.mass.mode = MassSpec::Mode::PerVertex;
        cloth.mass.perVertex = {0.1, 0.3};
        QCOMPARE(std::get<double>(clothFieldValue(cloth, "mass")), 0.2);
        setClothField(cloth, "mass", 0.5);
        QVERIFY(cloth.mass.perVertex.empty());
        QCOMPARE(cloth.mass.value, 0.5);
        setClothField(cloth, "mass_mode", std::string("density"));
        QVERIFY(cloth.mass.mode == MassSpec::Mode::Density);
    }

    void setOnTheCommandLineBuildsTheSameCloth() {
        // A 5 x 3 grid, 1.5 m wide and 0.8 m high in the xz plane from (0.5, 2, 0), written in a
        // file, against the default grid changed by --set.
        const Scene written = parseScene(
            "weft: 1\ncloth:\n  grid: {rows: 5, cols: 3, width: 1.5, height: 0.8, origin: "
            "[0.5, 2, 0], plane: xz}\n  density: 0.2\n  springs: {bend: false}\n"
            "integrator: {type: semi_implicit_euler}\n",
            "written.yaml", test::plugins());
        Scene set = parseScene("weft: 1\ncloth: {grid: {}}\nintegrator: {type: semi_implicit_euler}\n",
                               "set.yaml", test::plugins());
        for (const char* assignment :
             {"cloth.grid.rows=5", "cloth.grid.cols=3", "cloth.grid.width=1.5",
              "cloth.grid.height=0.8", "cloth.grid.origin=0.5,2,0", "cloth.grid.plane=xz",
              "cloth.mass_mode=density", "cloth.mass=0.2", "cloth.bend.enabled=false"})
            set.setFromAssignment(assignment);
        QCOMPARE(sceneToYaml(set), sceneToYaml(written));

        const Cloth cloth = buildCloth(set.cloth, {});
        QCOMPARE(cloth.particleCount(), std::size_t(15));
        // Vertex (row, col) of an xz grid sits at origin + (col w / (cols-1), 0, row h / (rows-1)).
        for (int row = 0; row < 5; ++row)
            for (int col = 0; col < 3; ++col) {
                const Vec3 expected(0.5f + col * 0.75f, 2.0f, row * 0.2f);
                QVERIFY((cloth.x[row * 3 + col] - expected).norm() < 1e-6f);
            }
        // 0.2 kg/m² over 1.5 m x 0.8 m.
        double total = 0;
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) total += cloth.mass[p];
        QVERIFY(std::abs(total - 0.2 * 1.5 * 0.8) < 1e-6);

        try {
            set.setFromAssignment("cloth.grid.rows=one");
            QFAIL("a word was read as a number");
        } catch (const ParameterError& e) {
            QVERIFY2(std::string(e.what()).rfind("cloth.grid.rows:", 0) == 0, e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestClothParameters)
#include "test_cloth_parameters.moc"
