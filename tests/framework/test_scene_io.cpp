// YAML scenes: the documented example loads as written, every kind of error is reported at
// its line and column (all of them, not just the first), and saving writes what loading
// reads back, atomically.
//
// Components come from tests/support/TestComponents (built-ins); no plugin is loaded. Line
// and column numbers in the expectations are counted by hand in the texts beside them.

#include "ChildProcess.h"
#include "TestComponents.h"
#include "TestSupport.h"

#include <weft/SceneIO.h>

#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

using namespace weft;

namespace {

std::unique_ptr<Registry> makeRegistry() {
    auto registry = std::make_unique<Registry>();
    test::addTestComponents(*registry);
    test::addStandardStandIns(*registry);
    return registry;
}

bool contains(const std::string& text, const std::string& fragment) {
    return text.find(fragment) != std::string::npos;
}

std::vector<Diagnostic> diagnosticsOf(const std::string& text, const Registry& registry) {
    try {
        parseScene(text, "test.yaml", registry);
    } catch (const SceneError& e) {
        return e.diagnostics();
    }
    return {};
}

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeFile(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

std::string listing(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += d.toString() + "\n";
    return text;
}

// The last line of many cases.
const std::string kIntegrator = "integrator: {type: semi_implicit_euler}\n";

// Lines 1-3 of most error cases: a sound scene to which each case adds one mistake.
const std::string kHead = "weft: 1\n"
                          "cloth: {grid: {rows: 4, cols: 4}}\n"
                          "integrator: {type: semi_implicit_euler}\n";

// The same scene: the same cloth description, components (type, name, enabled, every
// parameter value exactly) and events.
void compareScenes(const Scene& a, const Scene& b) {
    QCOMPARE(a.name, b.name);
    const ClothSpec& ca = a.cloth;
    const ClothSpec& cb = b.cloth;
    QCOMPARE(ca.grid.has_value(), cb.grid.has_value());
    if (ca.grid) {
        QCOMPARE(ca.grid->rows, cb.grid->rows);
        QCOMPARE(ca.grid->cols, cb.grid->cols);
        QCOMPARE(ca.grid->width, cb.grid->width);
        QCOMPARE(ca.grid->height, cb.grid->height);
        QVERIFY(ca.grid->origin == cb.grid->origin);
        QCOMPARE(ca.grid->plane, cb.grid->plane);
    }
    QCOMPARE(ca.mesh, cb.mesh);
    QCOMPARE(ca.mass.mode, cb.mass.mode);
    QCOMPARE(ca.mass.value, cb.mass.value);
    QCOMPARE(ca.mass.perVertex, cb.mass.perVertex);
    const SpringClassSpec* classesA[] = {&ca.structural, &ca.shear, &ca.bend};
    const SpringClassSpec* classesB[] = {&cb.structural, &cb.shear, &cb.bend};
    for (int k = 0; k < 3; ++k) {
        QCOMPARE(classesA[k]->enabled, classesB[k]->enabled);
        if (classesA[k]->enabled) {
            QCOMPARE(classesA[k]->stiffness, classesB[k]->stiffness);
            QCOMPARE(classesA[k]->damping, classesB[k]->damping);
        }
    }
    QCOMPARE(ca.springList.size(), cb.springList.size());
    for (std::size_t s = 0; s < ca.springList.size(); ++s) {
        QCOMPARE(ca.springList[s].i, cb.springList[s].i);
        QCOMPARE(ca.springList[s].j, cb.springList[s].j);
        QCOMPARE(ca.springList[s].stiffness, cb.springList[s].stiffness);
        QCOMPARE(ca.springList[s].restLength, cb.springList[s].restLength);
        QCOMPARE(ca.springList[s].damping, cb.springList[s].damping);
    }
    QCOMPARE(ca.texture, cb.texture);

    const auto componentsA = a.components();
    const auto componentsB = b.components();
    QCOMPARE(componentsA.size(), componentsB.size());
    QCOMPARE(a.forces.size(), b.forces.size());
    QCOMPARE(a.colliders.size(), b.colliders.size());
    QCOMPARE(a.constraints.size(), b.constraints.size());
    for (std::size_t k = 0; k < componentsA.size(); ++k) {
        const Component& x = *componentsA[k];
        const Component& y = *componentsB[k];
        QCOMPARE(x.type(), y.type());
        QCOMPARE(x.name(), y.name());
        QCOMPARE(x.hasExplicitName(), y.hasExplicitName());
        QCOMPARE(x.enabled(), y.enabled());
        QCOMPARE(x.params().names(), y.params().names());
        for (const Parameter& p : x.params().all())
            QVERIFY2(p.get() == y.params().get(p.spec.name),
                     (x.name() + "." + p.spec.name + ": " + formatValue(p.get()) + " became " +
                      formatValue(y.params().get(p.spec.name)))
                         .c_str());
    }
    QCOMPARE(a.events.size(), b.events.size());
    for (std::size_t e = 0; e < a.events.size(); ++e) {
        QCOMPARE(a.events[e].at, b.events[e].at);
        QCOMPARE(a.events[e].component, b.events[e].component);
        QCOMPARE(a.events[e].action, b.events[e].action);
        QVERIFY(a.events[e].args == b.events[e].args);
    }
}

}  // namespace

class TestSceneIO : public QObject {
    Q_OBJECT
private slots:
    // The example of the format documentation, exactly as written there.
    void theFormatExampleLoads() {
        const auto registry = makeRegistry();
        const std::filesystem::path file = test::dataPath("scenes/format_example.yaml");
        const Scene scene = loadScene(file, *registry);

        QCOMPARE(scene.file, file);
        QCOMPARE(scene.name, std::string("Curtain"));
        QVERIFY(scene.cloth.grid.has_value());
        const GridSpec& grid = *scene.cloth.grid;
        QCOMPARE(grid.rows, 32);
        QCOMPARE(grid.cols, 32);
        QCOMPARE(grid.width, 2.0);
        QCOMPARE(grid.height, 2.0);
        QVERIFY(grid.origin == Vec3d(-1, 0, 0));
        QCOMPARE(grid.plane, GridSpec::Plane::XY);
        QVERIFY(scene.cloth.mesh.empty());
        QCOMPARE(scene.cloth.mass.mode, MassSpec::Mode::Total);
        QCOMPARE(scene.cloth.mass.value, 1.0);
        QVERIFY(scene.cloth.structural.enabled);
        QCOMPARE(scene.cloth.structural.stiffness, 1000.0);
        QCOMPARE(scene.cloth.structural.damping, 0.5);
        QVERIFY(scene.cloth.shear.enabled);
        QCOMPARE(scene.cloth.shear.stiffness, 500.0);
        QCOMPARE(scene.cloth.shear.damping, 0.5);
        QVERIFY(scene.cloth.bend.enabled);
        QCOMPARE(scene.cloth.bend.stiffness, 50.0);
        QCOMPARE(scene.cloth.bend.damping, 0.1);
        QVERIFY(scene.cloth.springList.empty());

        QVERIFY(scene.integrator);
        QCOMPARE(scene.integrator->type(), std::string("semi_implicit_euler"));
        QCOMPARE(scene.integrator->timeStep(), 0.00025);
        QCOMPARE(scene.integrator->params().getReal("viscosity"), 0.9998);
        QCOMPARE(scene.integrator->substeps(), 1);

        QCOMPARE(scene.forces.size(), std::size_t(3));
        QCOMPARE(scene.forces[0]->type(), std::string("springs"));
        QCOMPARE(scene.forces[1]->type(), std::string("gravity"));
        QVERIFY(scene.forces[1]->params().getVec3("g") == Vec3d(0, -9.81, 0));
        QCOMPARE(scene.forces[2]->type(), std::string("wind"));
        QVERIFY(scene.forces[2]->params().getVec3("force") == Vec3d(0.002, 0, 0.0008));

        QCOMPARE(scene.colliders.size(), std::size_t(2));
        QCOMPARE(scene.colliders[0]->type(), std::string("plane"));
        QVERIFY(scene.colliders[0]->params().getVec3("point") == Vec3d(0, -10, 0));
        QVERIFY(scene.colliders[0]->params().getVec3("normal") == Vec3d(0, 1, 0));
        QCOMPARE(scene.colliders[1]->type(), std::string("sphere"));
        QVERIFY(scene.colliders[1]->params().getVec3("center") == Vec3d(0, -3, 0));
        QCOMPARE(scene.colliders[1]->params().getReal("radius"), 1.0);

        QCOMPARE(scene.constraints.size(), std::size_t(1));
        QCOMPARE(scene.constraints[0]->type(), std::string("pins"));
        QCOMPARE(scene.constraints[0]->params().getIntList("vertices"), (IntList{0, 31}));

        for (Component* c : scene.components()) {
            QVERIFY(!c->hasExplicitName());
            QVERIFY(c->enabled());
        }
        QCOMPARE(scene.events.size(), std::size_t(1));
        QCOMPARE(scene.events[0].at, 2.0);
        QCOMPARE(scene.events[0].component, std::string("pins"));
        QCOMPARE(scene.events[0].action, std::string("release"));
        QVERIFY(scene.events[0].args.empty());
        QVERIFY(scene.problems().empty());
    }

    void omittedKeysTakeTheirDefaults() {
        const auto registry = makeRegistry();
        const Scene scene =
            parseScene("weft: 1\ncloth: {grid: {}}\n" + kIntegrator, "defaults.yaml", *registry);
        const GridSpec defaults;
        const ClothSpec clothDefaults;
        QCOMPARE(scene.name, std::string("Untitled"));
        QCOMPARE(scene.file, std::filesystem::path("defaults.yaml"));
        QCOMPARE(scene.cloth.grid->rows, defaults.rows);
        QCOMPARE(scene.cloth.grid->cols, defaults.cols);
        QCOMPARE(scene.cloth.grid->width, defaults.width);
        QCOMPARE(scene.cloth.grid->height, defaults.height);
        QVERIFY(scene.cloth.grid->origin == defaults.origin);
        QCOMPARE(scene.cloth.grid->plane, defaults.plane);
        QCOMPARE(scene.cloth.mass.mode, MassSpec::Mode::Total);
        QCOMPARE(scene.cloth.mass.value, 1.0);
        // No `springs:`: all three classes with the ClothSpec defaults.
        QVERIFY(scene.cloth.structural.enabled && scene.cloth.shear.enabled &&
                scene.cloth.bend.enabled);
        QCOMPARE(scene.cloth.structural.stiffness, clothDefaults.structural.stiffness);
        QCOMPARE(scene.cloth.shear.damping, clothDefaults.shear.damping);
        QCOMPARE(scene.cloth.bend.stiffness, clothDefaults.bend.stiffness);
        QCOMPARE(scene.integrator->timeStep(), 1e-3);  // the stand-in's declared default
        QVERIFY(scene.forces.empty() && scene.colliders.empty() && scene.constraints.empty());
        QVERIFY(scene.events.empty());

        // `grid:` with no value is the default grid as well.
        const Scene bare =
            parseScene("weft: 1\ncloth:\n  grid:\n" + kIntegrator, "bare.yaml", *registry);
        QCOMPARE(bare.cloth.grid->rows, defaults.rows);
    }

    void springClassesAndAuthoredSprings() {
        const auto registry = makeRegistry();
        auto cloth = [&](const std::string& clothText) {
            return parseScene("weft: 1\ncloth: " + clothText + "\n" + kIntegrator, "springs.yaml",
                              *registry)
                .cloth;
        };
        // A class map without a key keeps that key's default; unnamed classes stay enabled.
        const ClothSpec partial =
            cloth("{grid: {}, springs: {shear: {stiffness: 7}, bend: false}}");
        QVERIFY(partial.structural.enabled);
        QCOMPARE(partial.structural.stiffness, 1000.0);
        QVERIFY(partial.shear.enabled);
        QCOMPARE(partial.shear.stiffness, 7.0);
        QCOMPARE(partial.shear.damping, 0.5);
        QVERIFY(!partial.bend.enabled);

        // With a list, only the classes named are generated.
        const ClothSpec listed = cloth("{grid: {rows: 3, cols: 3}, springs: {shear: {damping: 2}, "
                                       "list: [[0, 1, 10, 0.5], [1, 2, 20, 0.25, 0.3]]}}");
        QVERIFY(!listed.structural.enabled);
        QVERIFY(!listed.bend.enabled);
        QVERIFY(listed.shear.enabled);
        QCOMPARE(listed.shear.stiffness, 500.0);
        QCOMPARE(listed.shear.damping, 2.0);
        QCOMPARE(listed.springList.size(), std::size_t(2));
        QCOMPARE(listed.springList[0].i, Index(0));
        QCOMPARE(listed.springList[0].j, Index(1));
        QCOMPARE(listed.springList[0].stiffness, 10.0);
        QCOMPARE(listed.springList[0].restLength, 0.5);
        QCOMPARE(listed.springList[0].damping, 0.0);
        QCOMPARE(listed.springList[1].i, Index(1));
        QCOMPARE(listed.springList[1].j, Index(2));
        QCOMPARE(listed.springList[1].stiffness, 20.0);
        QCOMPARE(listed.springList[1].restLength, 0.25);
        QCOMPARE(listed.springList[1].damping, 0.3);
    }

    void massModesMeshAndTexture() {
        const auto registry = makeRegistry();
        auto cloth = [&](const std::string& clothText) {
            return parseScene("weft: 1\ncloth: " + clothText + "\n" + kIntegrator, "mass.yaml",
                              *registry)
                .cloth;
        };
        const ClothSpec each = cloth("{grid: {}, vertex_mass: 0.01}");
        QCOMPARE(each.mass.mode, MassSpec::Mode::PerVertex);
        QCOMPARE(each.mass.value, 0.01);
        QVERIFY(each.mass.perVertex.empty());
        const ClothSpec list =
            cloth("{grid: {rows: 2, cols: 2}, vertex_mass: [0.1, 0.2, 0.3, 0.4]}");
        QCOMPARE(list.mass.mode, MassSpec::Mode::PerVertex);
        QCOMPARE(list.mass.perVertex, (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
        const ClothSpec density = cloth("{grid: {}, density: 0.2}");
        QCOMPARE(density.mass.mode, MassSpec::Mode::Density);
        QCOMPARE(density.mass.value, 0.2);
        const ClothSpec mesh = cloth("{mesh: meshes/flag.obj, texture: textures/flag.png}");
        QVERIFY(!mesh.grid);
        QCOMPARE(mesh.mesh, std::string("meshes/flag.obj"));
        QCOMPARE(mesh.texture, std::string("textures/flag.png"));
    }

    // test_force declares one parameter of every type; each YAML form converts to its value.
    void everyParameterTypeConverts() {
        const auto registry = makeRegistry();
        const Scene scene = parseScene(kHead + "forces:\n"
                                               "  - type: test_force\n"
                                               "    name: probe\n"
                                               "    enabled: false\n"
                                               "    flag: true\n"
                                               "    count: 7\n"
                                               "    strength: 2.5e1\n"
                                               "    direction: [1, -2.5, .5]\n"
                                               "    mode: gusty\n"
                                               "    label: hello world\n"
                                               "    data_file: \"data/x 1.txt\"\n"
                                               "    indices: [4, 5, 6]\n",
                                       "types.yaml", *registry);
        QCOMPARE(scene.forces.size(), std::size_t(1));
        const Component& probe = *scene.forces[0];
        QCOMPARE(probe.name(), std::string("probe"));
        QVERIFY(probe.hasExplicitName());
        QVERIFY(!probe.enabled());
        QCOMPARE(probe.params().getBool("flag"), true);
        QCOMPARE(probe.params().getInt("count"), std::int64_t(7));
        QCOMPARE(probe.params().getReal("strength"), 25.0);
        QVERIFY(probe.params().getVec3("direction") == Vec3d(1, -2.5, 0.5));
        QCOMPARE(probe.params().getString("mode"), std::string("gusty"));
        QCOMPARE(probe.params().getString("label"), std::string("hello world"));
        QCOMPARE(probe.params().getString("data_file"), std::string("data/x 1.txt"));
        QCOMPARE(probe.params().getIntList("indices"), (IntList{4, 5, 6}));
    }

    // Arguments are converted with the action's declared types: the integer 2 becomes the
    // real 2.0 that `kick`'s `amount` declares. "integrator" names the integrator.
    void eventArgumentsTakeTheActionsTypes() {
        const auto registry = makeRegistry();
        const Scene scene =
            parseScene("weft: 1\ncloth: {grid: {}}\nintegrator: {type: test_integrator}\n"
                       "constraints:\n  - {type: test_constraint, name: holder}\n"
                       "events:\n"
                       "  - {at: 0.5, do: holder.kick, args: {amount: 2}}\n"
                       "  - {at: 0, do: integrator.kick}\n",
                       "events.yaml", *registry);
        QCOMPARE(scene.events.size(), std::size_t(2));
        QCOMPARE(scene.events[0].at, 0.5);
        QCOMPARE(scene.events[0].component, std::string("holder"));
        QCOMPARE(scene.events[0].action, std::string("kick"));
        QCOMPARE(scene.events[0].args.size(), std::size_t(1));
        QVERIFY(std::holds_alternative<double>(scene.events[0].args.at("amount")));
        QCOMPARE(std::get<double>(scene.events[0].args.at("amount")), 2.0);
        QCOMPARE(scene.events[1].component, std::string("integrator"));
        QVERIFY(scene.events[1].args.empty());
    }

    void errorsAreLocated_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("fragment");
        auto row = [](const char* name, const std::string& text, int line, int column,
                      const char* fragment) {
            QTest::newRow(name) << QString::fromStdString(text) << line << column
                                << QString(fragment);
        };
        // "cloth: {grid: {rows: 3}]": the ']' is the 24th character.
        row("syntax error", "weft: 1\ncloth: {grid: {rows: 3}]\n", 2, 24, "YAML syntax error");
        row("tab indentation", "weft: 1\n\tname: x\n", 2, 1, "YAML syntax error");
        // "  grid: {rows: abc}": 'abc' starts at column 16.
        row("wrong type in the cloth", "weft: 1\ncloth:\n  grid: {rows: abc}\n" + kIntegrator, 3,
            16, "cloth.grid.rows: expected an integer, got 'abc'");
        // "  - {type: gravity, g: fast}": 'fast' at column 24.
        row("wrong parameter type", kHead + "forces:\n  - {type: gravity, g: fast}\n", 5, 24,
            "gravity.g: expected three numbers [x, y, z], got 'fast'");
        // "    g:" with no value: reported at the key, column 5.
        row("parameter without a value", kHead + "forces:\n  - type: gravity\n    g:\n", 6, 5,
            "gravity.g: expected three numbers [x, y, z], got nothing");
        row("unknown top-level key", kHead + "colour: red\n", 4, 1,
            "unknown key 'colour' in the scene; valid keys: weft, name, cloth, integrator, forces, "
            "colliders, constraints, events");
        row("unknown cloth key", "weft: 1\ncloth:\n  grid: {}\n  colour: red\n" + kIntegrator, 4, 3,
            "valid keys: grid, mesh, mass, vertex_mass, density, springs, texture");
        row("unknown grid key", "weft: 1\ncloth: {grid: {rowz: 3}}\n" + kIntegrator, 2, 16,
            "valid keys: rows, cols, width, height, origin, plane");
        // "  - {type: gravity, gee: [0, 0, 0]}": 'gee' at column 21.
        row("unknown parameter", kHead + "forces:\n  - {type: gravity, gee: [0, 0, 0]}\n", 5, 21,
            "gravity has no parameter 'gee'; its parameters are g");
        // "  - {type: gravty}": the type's value at column 12.
        row("unknown component type", kHead + "forces:\n  - {type: gravty}\n", 5, 12,
            "unknown force type 'gravty'; valid force types: gravity, springs, test_force, wind");
        row("collider among the forces", kHead + "forces:\n  - {type: plane}\n", 5, 12,
            "'plane' is a collider, not a force");
        // "integrator: {type: gravity}": 'gravity' at column 20.
        row("force as the integrator", "weft: 1\ncloth: {grid: {}}\nintegrator: {type: gravity}\n",
            3, 20, "'gravity' is a force");
        row("component without a type", kHead + "forces:\n  - {g: [0, 0, 0]}\n", 5, 5,
            "forces[0] has no `type`; valid force types: gravity, springs, test_force, wind");
        // "  - {type: test_force, count: 11}": '11' at column 31; count's range is [0, 10].
        row("out of range", kHead + "forces:\n  - {type: test_force, count: 11}\n", 5, 31,
            "test_force.count: value 11 is out of range: [0, 10]");
        row("not a choice", kHead + "forces:\n  - {type: test_force, mode: stormy}\n", 5, 30,
            "'stormy' is not one of calm, gusty, wild");
        // "  - {type: test_force, strength: .nan}": '.nan' at column 34.
        row("NaN parameter", kHead + "forces:\n  - {type: test_force, strength: .nan}\n", 5, 34,
            "test_force.strength: value is nan, not a finite number");
        // "cloth: {grid: {width: .nan}}": '.nan' at column 23.
        row("NaN in the cloth", "weft: 1\ncloth: {grid: {width: .nan}}\n" + kIntegrator, 2, 23,
            "cloth.grid.width is nan; expected a finite number");
        row("infinite vector component",
            "weft: 1\ncloth: {grid: {origin: [0, .inf, 0]}}\n" + kIntegrator, 2, 28,
            "cloth.grid.origin[1] is inf; expected a finite number");
        row("missing version", "cloth: {grid: {}}\n" + kIntegrator, 1, 1, "missing `weft: 1`");
        row("wrong version", "weft: 2\ncloth: {grid: {}}\n" + kIntegrator, 1, 7,
            "scene format version 2 is not supported; this Weft reads version 1");
        row("grid and mesh", "weft: 1\ncloth:\n  grid: {}\n  mesh: flag.obj\n" + kIntegrator, 4, 3,
            "cloth has both `grid` and `mesh`");
        row("neither grid nor mesh", "weft: 1\ncloth: {mass: 1}\n" + kIntegrator, 2, 1,
            "cloth needs either `grid");
        // "cloth: {grid: {}, mass: 1, density: 2}": 'density' at column 28.
        row("two mass modes", "weft: 1\ncloth: {grid: {}, mass: 1, density: 2}\n" + kIntegrator, 2,
            28, "give at most one of mass");
        row("negative mass", "weft: 1\ncloth: {grid: {}, mass: -1}\n" + kIntegrator, 2, 25,
            "cloth.mass is -1; expected a number > 0");
        row("too few rows", "weft: 1\ncloth: {grid: {rows: 1}}\n" + kIntegrator, 2, 22,
            "a grid needs at least 2 rows");
        // "    shear: {stiffness: -5}": '-5' at column 24.
        row("negative stiffness",
            "weft: 1\ncloth:\n  grid: {}\n  springs:\n    shear: {stiffness: -5}\n"
            "integrator: {type: semi_implicit_euler}\n",
            5, 24, "cloth.springs.shear.stiffness is -5; expected a number >= 0");
        // "cloth: {grid: {rows: 2, cols: 2}, springs: {list: [[0, 4, 1, 1]]}}": '4' at column 56.
        row("spring index outside the grid",
            "weft: 1\ncloth: {grid: {rows: 2, cols: 2}, springs: {list: [[0, 4, 1, 1]]}}\n"
            "integrator: {type: semi_implicit_euler}\n",
            2, 56, "cloth.springs.list[0].j is 4; expected a vertex index in [0, 3]");
        row("non-positive rest length",
            "weft: 1\ncloth: {grid: {rows: 2, cols: 2}, springs: {list: [[0, 1, 1, 0]]}}\n"
            "integrator: {type: semi_implicit_euler}\n",
            2, 62, "cloth.springs.list[0].rest_length is 0; expected a number > 0");
        row("vertex masses do not match the grid",
            "weft: 1\ncloth: {grid: {rows: 2, cols: 2}, vertex_mass: [1, 1, 1]}\n"
            "integrator: {type: semi_implicit_euler}\n",
            2, 48, "cloth.vertex_mass lists 3 masses; the grid has 4 vertices");
        row("missing integrator", "weft: 1\ncloth: {grid: {}}\n", 1, 1, "missing `integrator`");
        row("missing cloth", "weft: 1\n" + kIntegrator, 1, 1, "missing `cloth`");
        row("key given twice", kHead + "name: a\nname: b\n", 5, 1,
            "key 'name' appears twice (first on line 4)");
        // The second gravity is the duplicate: its type's value on line 6, column 12.
        row("duplicate names", kHead + "forces:\n  - {type: gravity}\n  - {type: gravity}\n", 6, 12,
            "two components are named 'gravity'");
        // "  - {type: test_force, name: breeze}": the name's value at column 30.
        row("duplicate explicit names",
            kHead +
                "forces:\n  - {type: wind, name: breeze}\n  - {type: test_force, name: breeze}\n",
            6, 30, "two components are named 'breeze'");
        row("name with a dot", kHead + "forces:\n  - {type: wind, name: a.b}\n", 5, 24,
            "a component name is a word without '.'");
        // "  - {at: 1.0, do: nobody.release}": the `do` value at column 19.
        row("event naming an unknown component",
            kHead + "events:\n  - {at: 1.0, do: nobody.release}\n", 5, 19,
            "names no component 'nobody'");
        row("event naming an unknown action",
            kHead + "constraints:\n  - {type: pins}\nevents:\n  - {at: 1.0, do: pins.explode}\n", 7,
            19, "pins has no action 'explode'");
        row("event at a negative time",
            kHead + "constraints:\n  - {type: pins}\nevents:\n  - {at: -1, do: pins.release}\n", 7,
            10, "events[0].at is -1; expected a number >= 0");
        row("event without an action", kHead + "events:\n  - {at: 1, do: pins}\n", 5, 17,
            "expected COMPONENT.ACTION");
        // "  - {at: 1, do: test_constraint.kick, args: {amount: 20}}": '20' at column 54.
        row("event argument out of range",
            kHead + "constraints:\n  - {type: test_constraint}\nevents:\n"
                    "  - {at: 1, do: test_constraint.kick, args: {amount: 20}}\n",
            7, 54, "test_constraint.kick.amount: value 20 is out of range: [0, 10]");
        row("event argument unknown",
            kHead + "constraints:\n  - {type: test_constraint}\nevents:\n"
                    "  - {at: 1, do: test_constraint.kick, args: {force: 2}}\n",
            7, 46, "test_constraint.kick has no argument 'force'; its arguments are amount");
        row("forces not a list", kHead + "forces: {type: gravity}\n", 4, 9,
            "forces: expected a list");
        row("a second document", kHead + "---\nweft: 1\n", 5, 1, "one YAML document");
    }

    void errorsAreLocated() {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, fragment);
        const auto registry = makeRegistry();
        const auto diagnostics = diagnosticsOf(text.toStdString(), *registry);
        QVERIFY2(diagnostics.size() == 1, listing(diagnostics).c_str());
        const Diagnostic& d = diagnostics.front();
        QCOMPARE(d.file, std::string("test.yaml"));
        QVERIFY2(contains(d.message, fragment.toStdString()), d.message.c_str());
        QCOMPARE(d.line, line);
        QCOMPARE(d.column, column);
        QCOMPARE(d.toString(), "test.yaml:" + std::to_string(line) + ":" + std::to_string(column) +
                                   ": " + d.message);
    }

    // One file, six mistakes in four sections written out of the usual order: all six are
    // reported, in file order, and what() lists them one per line.
    void everyErrorOfAFileIsReported() {
        const std::string text =
            "weft: 1\n"                                         // 1
            "name: Several\n"                                   // 2
            "events:\n"                                         // 3
            "  - {at: 1.0, do: ghost.release}\n"                // 4: ghost at 19
            "cloth:\n"                                          // 5
            "  grid: {rows: 1}\n"                               // 6: 1 at 16
            "  mass: 0\n"                                       // 7: 0 at 9
            "integrator: {type: semi_implicit_euler, dt: 5}\n"  // 8: 5 at 45 (dt <= 0.1)
            "forces:\n"                                         // 9
            "  - {type: gravty}\n"                              // 10: gravty at 12
            "  - {type: wind, force: [0, .inf, 0]}\n";          // 11: the list at 25
        const auto registry = makeRegistry();
        std::vector<Diagnostic> diagnostics;
        std::string what;
        try {
            parseScene(text, "several.yaml", *registry);
            QFAIL("the scene loaded");
        } catch (const SceneError& e) {
            diagnostics = e.diagnostics();
            what = e.what();
        }
        const std::vector<std::pair<int, int>> expected = {{4, 19}, {6, 16},  {7, 9},
                                                           {8, 45}, {10, 12}, {11, 25}};
        QVERIFY2(diagnostics.size() == expected.size(), listing(diagnostics).c_str());
        for (std::size_t k = 0; k < expected.size(); ++k) {
            QCOMPARE(diagnostics[k].line, expected[k].first);
            QCOMPARE(diagnostics[k].column, expected[k].second);
        }
        QVERIFY(contains(diagnostics[0].message, "ghost"));
        QVERIFY(contains(diagnostics[3].message, "semi_implicit_euler.dt"));
        QVERIFY(contains(diagnostics[5].message, "wind.force: component 1 is inf"));
        std::string joined = listing(diagnostics);
        joined.pop_back();
        QCOMPARE(what, joined);
    }

    void diagnosticText() {
        QCOMPARE((Diagnostic{"a.yaml", 3, 7, "bad"}).toString(), std::string("a.yaml:3:7: bad"));
        QCOMPARE((Diagnostic{"a.yaml", 3, 0, "bad"}).toString(), std::string("a.yaml:3: bad"));
        QCOMPARE((Diagnostic{"a.yaml", 0, 0, "bad"}).toString(), std::string("a.yaml: bad"));
        QCOMPARE((Diagnostic{"", 0, 0, "bad"}).toString(), std::string("bad"));
    }

    void unreadableFilesAreDiagnosed() {
        const auto registry = makeRegistry();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::filesystem::path folder = dir.path().toStdString();
        for (const std::filesystem::path& file : {folder / "absent.yaml", folder}) {
            try {
                loadScene(file, *registry);
                QFAIL("loaded");
            } catch (const SceneError& e) {
                QCOMPARE(e.diagnostics().size(), std::size_t(1));
                QCOMPARE(e.diagnostics()[0].file, file.string());
                QVERIFY2(contains(e.what(), file.string()), e.what());
            }
        }
        // A file's problems carry its path.
        writeFile(folder / "bad.yaml", "weft: 1\ncloth: {grid: {}}\nintegrator: {type: nope}\n");
        try {
            loadScene(folder / "bad.yaml", *registry);
            QFAIL("loaded");
        } catch (const SceneError& e) {
            QCOMPARE(e.diagnostics().size(), std::size_t(1));
            QCOMPARE(e.diagnostics()[0].toString().rfind((folder / "bad.yaml").string() + ":3:20: ",
                                                         0),
                     std::size_t(0));
        }
    }

    // The writer's layout, compared with the text written by hand: the format example comes
    // back in its canonical form (every parameter, reals with a decimal point).
    void savedTextOfTheExample() {
        const auto registry = makeRegistry();
        const Scene scene = loadScene(test::dataPath("scenes/format_example.yaml"), *registry);
        const std::string expected =
            "weft: 1\n"
            "name: Curtain\n"
            "cloth:\n"
            "  grid: {rows: 32, cols: 32, width: 2.0, height: 2.0, origin: [-1, 0, 0], plane: xy}\n"
            "  mass: 1.0\n"
            "  springs:\n"
            "    structural: {stiffness: 1000.0, damping: 0.5}\n"
            "    shear: {stiffness: 500.0, damping: 0.5}\n"
            "    bend: {stiffness: 50.0, damping: 0.1}\n"
            "integrator: {type: semi_implicit_euler, dt: 0.00025, substeps: 1, viscosity: 0.9998}\n"
            "forces:\n"
            "  - {type: springs}\n"
            "  - {type: gravity, g: [0, -9.81, 0]}\n"
            "  - {type: wind, force: [0.002, 0, 0.0008]}\n"
            "colliders:\n"
            "  - {type: plane, point: [0, -10, 0], normal: [0, 1, 0]}\n"
            "  - {type: sphere, center: [0, -3, 0], radius: 1.0}\n"
            "constraints:\n"
            "  - {type: pins, vertices: [0, 31]}\n"
            "events:\n"
            "  - {at: 2.0, do: pins.release}\n";
        QCOMPARE(sceneToYaml(scene), expected);
    }

    // A component too long for one line is written as a block map.
    void savedTextOfALongComponent() {
        const auto registry = makeRegistry();
        Scene scene;
        scene.cloth.mesh = "flag.obj";
        scene.cloth.mass = {MassSpec::Mode::Density, 0.25, {}};
        scene.cloth.shear.enabled = false;
        scene.integrator =
            std::dynamic_pointer_cast<Integrator>(registry->create("semi_implicit_euler"));
        auto probe = std::dynamic_pointer_cast<Force>(registry->create("test_force"));
        probe->setName("probe");
        probe->setEnabled(false);
        probe->params().set("label", std::string("yes"));
        scene.forces.push_back(probe);
        const std::string expected =
            "weft: 1\n"
            "name: Untitled\n"
            "cloth:\n"
            "  mesh: flag.obj\n"
            "  density: 0.25\n"
            "  springs:\n"
            "    structural: {stiffness: 1000.0, damping: 0.5}\n"
            "    shear: false\n"
            "    bend: {stiffness: 50.0, damping: 0.1}\n"
            "integrator: {type: semi_implicit_euler, dt: 0.001, substeps: 1, viscosity: 1.0}\n"
            "forces:\n"
            "  - type: test_force\n"
            "    name: probe\n"
            "    enabled: false\n"
            "    flag: false\n"
            "    count: 3\n"
            "    strength: 1.5\n"
            "    direction: [0, 0, 1]\n"
            "    mode: calm\n"
            "    label: \"yes\"\n"
            "    data_file: \"\"\n"
            "    indices: []\n";
        QCOMPARE(sceneToYaml(scene), expected);
    }

    // Reals chosen to have no short decimal form, strings that YAML would read as something
    // else, long lists: save, load, and the scene and its text are the same.
    void saveThenLoadGivesTheSameScene() {
        const auto registry = makeRegistry();
        Scene scene;
        scene.name = "Curtain: take #2 \"final\"";
        GridSpec grid;
        grid.rows = 8;
        grid.cols = 8;
        grid.width = 1.0 / 3.0;
        grid.height = std::nextafter(2.0, 3.0);
        grid.origin = Vec3d(-0.0, 1e-300, 6.02214076e23);
        grid.plane = GridSpec::Plane::XZ;
        scene.cloth.grid = grid;
        scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
        for (int k = 0; k < 64; ++k) scene.cloth.mass.perVertex.push_back(1.0 / (k + 3));
        scene.cloth.structural = {true, 1234.5678901234567, 0.1 + 0.2};
        scene.cloth.bend.enabled = false;
        scene.cloth.springList = {{0, 9, 100.0 / 7.0, std::sqrt(2.0) / 7.0, 0.0},
                                  {3, 4, 0.0, 0.125, 1.0 / 9.0}};
        scene.cloth.texture = "textures/linen, washed.png";

        scene.integrator =
            std::dynamic_pointer_cast<Integrator>(registry->create("test_integrator"));
        scene.integrator->params().set("dt", 1.0 / 3000.0);
        scene.integrator->params().set("substeps", std::int64_t(4));
        auto force = std::dynamic_pointer_cast<Force>(registry->create("test_force"));
        force->setName("probe");
        force->params().set("flag", true);
        force->params().set("count", std::int64_t(10));
        force->params().set("strength", 100.0 / 3.0);
        force->params().set("direction", Vec3d(5e-324, -1.7976931348623157e308, 0.1));
        force->params().set("mode", std::string("wild"));
        force->params().set("label", std::string("42"));
        force->params().set("data_file", std::string("data/with\ttab\\and\"quote.txt"));
        IntList many;
        for (int k = 0; k < 120; ++k) many.push_back(k * 7);
        force->params().set("indices", many);
        scene.forces.push_back(force);
        scene.forces.push_back(std::dynamic_pointer_cast<Force>(registry->create("springs")));
        auto off = std::dynamic_pointer_cast<Force>(registry->create("wind"));
        off->setEnabled(false);
        scene.forces.push_back(off);
        scene.colliders.push_back(
            std::dynamic_pointer_cast<Collider>(registry->create("test_collider")));
        auto sphere = std::dynamic_pointer_cast<Collider>(registry->create("sphere"));
        sphere->params().set("radius", 0.7);
        scene.colliders.push_back(sphere);
        auto holder = std::dynamic_pointer_cast<Constraint>(registry->create("test_constraint"));
        holder->setName("holder");
        holder->params().set("label", std::string(""));
        scene.constraints.push_back(holder);
        scene.events.push_back({1.0 / 3.0, "holder", "kick", {{"amount", 2.5}}});
        scene.events.push_back({0.0, "integrator", "kick", {}});
        QVERIFY(scene.problems().empty());

        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::filesystem::path file =
            std::filesystem::path(dir.path().toStdString()) / "scene.yaml";
        saveScene(scene, file);
        const std::string text = readFile(file);
        QCOMPARE(text, sceneToYaml(scene));
        // Long lists are wrapped; no line is longer than the writer's limit.
        std::istringstream lines(text);
        std::size_t lineCount = 0;
        for (std::string line; std::getline(lines, line); ++lineCount)
            QVERIFY2(line.size() <= 100, line.c_str());
        QVERIFY(lineCount > 30);

        const Scene loaded = loadScene(file, *registry);
        compareScenes(scene, loaded);
        QVERIFY(std::signbit(loaded.cloth.grid->origin.x()));
        QCOMPARE(sceneToYaml(loaded), text);
    }

    void saveReplacesAnExistingFileWhole() {
        const auto registry = makeRegistry();
        const Scene scene = loadScene(test::dataPath("scenes/format_example.yaml"), *registry);
        QTemporaryDir dir;
        const std::filesystem::path file =
            std::filesystem::path(dir.path().toStdString()) / "scene.yaml";
        writeFile(file, std::string(20000, '#'));  // longer than the scene: no tail may remain
        saveScene(scene, file);
        QCOMPARE(readFile(file), sceneToYaml(scene));
        QCOMPARE(std::distance(std::filesystem::directory_iterator(dir.path().toStdString()),
                               std::filesystem::directory_iterator()),
                 std::ptrdiff_t(1));
    }

    void failedSavesThrowAndLeaveFilesAlone() {
        const auto registry = makeRegistry();
        const Scene scene = loadScene(test::dataPath("scenes/format_example.yaml"), *registry);
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();

        // A folder that does not exist: nothing is created.
        const std::filesystem::path missing = folder / "no_such_folder" / "scene.yaml";
        try {
            saveScene(scene, missing);
            QFAIL("saved into a missing folder");
        } catch (const std::runtime_error& e) {
            QVERIFY2(contains(e.what(), missing.string()), e.what());
        }
        QVERIFY(!std::filesystem::exists(folder / "no_such_folder"));

        // A target that cannot be replaced (a folder of that name): it stays as it was, and
        // no temporary file is left beside it.
        const std::filesystem::path occupied = folder / "occupied.yaml";
        std::filesystem::create_directory(occupied);
        writeFile(occupied / "inside.txt", "kept");
        try {
            saveScene(scene, occupied);
            QFAIL("saved over a folder");
        } catch (const std::runtime_error& e) {
            QVERIFY2(contains(e.what(), occupied.string()), e.what());
        }
        QVERIFY(std::filesystem::is_directory(occupied));
        QCOMPARE(readFile(occupied / "inside.txt"), std::string("kept"));
        QCOMPARE(std::distance(std::filesystem::directory_iterator(folder),
                               std::filesystem::directory_iterator()),
                 std::ptrdiff_t(1));
    }

    // Permission bits do not bind root, and the suite runs as root: the save runs in a child
    // that drops to uid 65534 first (as any other user it keeps its own, which the chmod binds).
    void saveIntoAReadOnlyFolderKeepsTheOldFile() {
        const auto registry = makeRegistry();
        const Scene scene = loadScene(test::dataPath("scenes/format_example.yaml"), *registry);
        QTemporaryDir dir;
        ::chmod(dir.path().toLocal8Bit().constData(), 0755);  // the child must reach the folder
        const std::filesystem::path folder =
            std::filesystem::path(dir.path().toStdString()) / "locked";
        std::filesystem::create_directory(folder);
        const std::filesystem::path file = folder / "scene.yaml";
        writeFile(file, "the old scene\n");
        ::chmod(folder.c_str(), 0555);
        test::ChildLimits limits;
        limits.unprivileged = true;
        const test::ChildResult child = test::runInChild(limits, [&]() -> std::string {
            try {
                saveScene(scene, file);
            } catch (const std::runtime_error& e) {
                return contains(e.what(), file.string()) && contains(e.what(), "Permission denied")
                           ? std::string()
                           : std::string("unclear message: ") + e.what();
            }
            return "the save succeeded";
        });
        ::chmod(folder.c_str(), 0755);
        QVERIFY2(child.exited && child.report.empty(), child.report.c_str());
        QCOMPARE(readFile(file), std::string("the old scene\n"));
        QCOMPARE(std::distance(std::filesystem::directory_iterator(folder),
                               std::filesystem::directory_iterator()),
                 std::ptrdiff_t(1));
    }
};

QTEST_GUILESS_MAIN(TestSceneIO)
#include "test_scene_io.moc"
