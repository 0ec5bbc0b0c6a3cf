// Problems found after loading are placed in the scene file from what the exception says it
// concerns (a ParameterError's component and parameter, a BuildError's cloth key), never by
// reading its message; the Simulation names the component of an error that leaves attach()
// without one; Scene::problems() says what each problem concerns.
//
// The components are this file's own, registered as built-ins, so that no plugin is loaded.

#include "BuiltinType.h"

#include <weft/ClothBuilder.h>
#include <weft/Constraint.h>
#include <weft/Integrator.h>
#include <weft/PluginApi.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <stdexcept>

using namespace weft;

namespace {

// Throws from attach() what its `throws` parameter chooses.
class Thrower final : public Constraint {
public:
    enum class Throws { Nothing, Fields, Prefixed, Bare, Foreign, Other };

    Thrower() {
        params().enumeration("throws", throws_,
                             {"nothing", "fields", "prefixed", "bare", "foreign", "other"},
                             Throws::Nothing);
        params().real("limit", limit_, 1.0);
        addAction(Action{"nudge",
                         "Does nothing.",
                         {kickSpec()},
                         [](ActionContext&, const ActionArgs&) {}});
    }
    void project(const StepContext&, Cloth&) override {}
    void attach(Cloth&) override {
        switch (throws_) {
        case Throws::Nothing: return;
        case Throws::Fields: throw ParameterError("", "limit", "is too small for this cloth");
        case Throws::Prefixed: throw ParameterError(name() + ".limit: is too small for this cloth");
        case Throws::Bare: throw ParameterError("is too small for this cloth");
        case Throws::Foreign: throw ParameterError("somebody", "else", "is to blame");
        case Throws::Other: throw std::runtime_error("out of luck");
        }
    }

private:
    static ParamSpec kickSpec() {
        ParamSpec spec;
        spec.name = "amount";
        spec.type = ParamType::Real;
        spec.defaultValue = 1.0;
        spec.min = 0.0;
        return spec;
    }

    Throws throws_ = Throws::Nothing;
    double limit_ = 1.0;
};

class Still final : public Integrator {
public:
    Still() : Integrator(1e-3, 0.1) {}
    void step(const StepContext&, Cloth&) override {}
};

const Registry& registry() {
    static const std::unique_ptr<Registry> made = [] {
        auto r = std::make_unique<Registry>();
        test::addBuiltinType<Thrower>(*r, "thrower", "problem location test");
        test::addBuiltinType<Still>(*r, "still", "problem location test");
        return r;
    }();
    return *made;
}

// Line 5 holds the thrower, named at column 27; with `withLimit`, the value of `limit` is at
// column 54 when `throws` is "fields".
Scene throwerScene(const std::string& throws, bool withLimit) {
    const std::string text = "weft: 1\n"
                             "cloth: {grid: {rows: 2, cols: 2}}\n"
                             "integrator: {type: still}\n"
                             "constraints:\n"
                             "  - {type: thrower, name: t1, throws: " +
                             throws + (withLimit ? ", limit: 3" : "") + "}\n";
    return parseScene(text, "thrower.yaml", registry());
}

// The ParameterError that building a simulation of `scene` throws.
ParameterError attachError(Scene& scene) {
    try {
        Simulation simulation(scene);
    } catch (const ParameterError& e) {
        return e;
    }
    return ParameterError("no error");
}

QString located(const Diagnostic& d) { return QString::fromStdString(d.toString()); }

// A scene whose parts were written at hand-picked places.
Scene placedScene() {
    Scene scene;
    scene.file = "placed.yaml";
    scene.sourceLocations = {{"cloth", {2, 1}},
                             {"cloth.mesh", {3, 9}},
                             {"pins", {8, 22}},
                             {"pins.vertices", {8, 40}}};
    return scene;
}

}  // namespace

class TestProblemLocation : public QObject {
    Q_OBJECT
private slots:
    void parameterErrorFields() {
        const ParameterError full("pins", "vertices", "vertex 16 is out of range");
        QCOMPARE(QString(full.what()), QString("pins.vertices: vertex 16 is out of range"));
        QCOMPARE(full.component(), std::string("pins"));
        QCOMPARE(full.parameter(), std::string("vertices"));
        QCOMPARE(full.detail(), std::string("vertex 16 is out of range"));
        QCOMPARE(QString(ParameterError("", "radius", "too small").what()),
                 QString("radius: too small"));
        QCOMPARE(QString(ParameterError("pins", "", "no action 'x'").what()),
                 QString("pins: no action 'x'"));
        QCOMPARE(QString(ParameterError("", "", "just this").what()), QString("just this"));
        const ParameterError bare("pins.vertices: as a message");
        QCOMPARE(QString(bare.what()), QString("pins.vertices: as a message"));
        QVERIFY(bare.component().empty());
        QVERIFY(bare.parameter().empty());
        QCOMPARE(bare.detail(), std::string("pins.vertices: as a message"));
        const ParameterError copy = full;  // shares its fields
        QCOMPARE(copy.parameter(), std::string("vertices"));
    }

    // The messages read as before; the fields say what they concern.
    void checksFillTheFields() {
        ParamSpec spec;
        spec.name = "amount";
        spec.type = ParamType::Real;
        spec.min = 0.0;
        try {
            checkValue(spec, -1.0, "wind");
            QFAIL("no error");
        } catch (const ParameterError& e) {
            QCOMPARE(QString(e.what()),
                     QString("wind.amount: value -1 is out of range: at least 0"));
            QCOMPARE(e.component(), std::string("wind"));
            QCOMPARE(e.parameter(), std::string("amount"));
        }
        try {
            checkValue(spec, -1.0, "pins.move");  // an action's argument
            QFAIL("no error");
        } catch (const ParameterError& e) {
            QVERIFY(QString(e.what()).startsWith("pins.move.amount: "));
            QCOMPARE(e.component(), std::string("pins"));
            QCOMPARE(e.parameter(), std::string("move.amount"));
        }

        Thrower thrower;
        thrower.setName("t1");
        try {
            thrower.params().set("limt", 1.0);
            QFAIL("no error");
        } catch (const ParameterError& e) {
            QVERIFY2(QString(e.what()).startsWith("t1: no parameter 'limt'; its parameters are"),
                     e.what());
            QCOMPARE(e.component(), std::string("t1"));
            QVERIFY(e.parameter().empty());
        }
        Cloth cloth;
        ActionContext context{cloth, 0.0};
        try {
            thrower.invoke("shove", context, {});
            QFAIL("no error");
        } catch (const ParameterError& e) {
            QCOMPARE(QString(e.what()), QString("t1: no action 'shove'; its actions are nudge"));
            QCOMPARE(e.component(), std::string("t1"));
        }
        try {
            thrower.invoke("nudge", context, {{"amout", 1.0}});
            QFAIL("no error");
        } catch (const ParameterError& e) {
            QCOMPARE(QString(e.what()), QString("t1.nudge: no argument 'amout'"));
            QCOMPARE(e.component(), std::string("t1"));
            QCOMPARE(e.parameter(), std::string("nudge"));
        }
    }

    void parameterErrorsArePlacedByTheirFields() {
        const Scene scene = placedScene();
        QCOMPARE(located(locateProblem(scene, ParameterError("pins", "vertices", "bad"))),
                 QString("placed.yaml:8:40: pins.vertices: bad"));
        // A parameter the file leaves at its default: at its component.
        QCOMPARE(located(locateProblem(scene, ParameterError("pins", "select", "bad"))),
                 QString("placed.yaml:8:22: pins.select: bad"));
        QCOMPARE(located(locateProblem(scene, ParameterError("pins", "release.vertex", "bad"))),
                 QString("placed.yaml:8:22: pins.release.vertex: bad"));
        // A component the file does not hold, or none: the fallback.
        QCOMPARE(located(locateProblem(scene, ParameterError("wind", "force", "bad"))),
                 QString("placed.yaml:2:1: wind.force: bad"));
        QCOMPARE(located(locateProblem(scene, ParameterError("", "vertices", "bad"), "cloth.mesh")),
                 QString("placed.yaml:3:9: vertices: bad"));
        // The message is not read: one that starts like a key still goes to the fallback.
        QCOMPARE(located(locateProblem(scene, ParameterError("pins.vertices: bad"))),
                 QString("placed.yaml:2:1: pins.vertices: bad"));
        QCOMPARE(located(locateProblem(scene, std::runtime_error("pins.vertices: bad"),
                                       "cloth.mesh")),
                 QString("placed.yaml:3:9: pins.vertices: bad"));
    }

    void buildErrorsArePlacedByTheirKey() {
        const Scene scene = placedScene();
        QCOMPARE(located(locateProblem(scene,
                                       BuildError("cloth.mesh", "mesh file 'a.obj' is empty"))),
                 QString("placed.yaml:3:9: mesh file 'a.obj' is empty"));
        // A part the file does not hold: the cloth.
        QCOMPARE(located(locateProblem(scene, BuildError("cloth.grid", "cloth.grid: too big"),
                                       "cloth.mesh")),
                 QString("placed.yaml:2:1: cloth.grid: too big"));
        QCOMPARE(located(locateProblem(scene, BuildError("mesh file 'a.obj': bad"), "cloth.mesh")),
                 QString("placed.yaml:3:9: mesh file 'a.obj': bad"));
        QCOMPARE(BuildError("cloth", "x").key(), std::string("cloth"));
        QVERIFY(BuildError("x").key().empty());
    }

    void messagesArePlacedAtAKey() {
        const Scene scene = placedScene();
        QCOMPARE(located(locateAt(scene, "cloth.mesh", "mesh file 'a.obj': dropped 1 triangle")),
                 QString("placed.yaml:3:9: mesh file 'a.obj': dropped 1 triangle"));
        QCOMPARE(located(locateAt(scene, "cloth.springs", "a note")),
                 QString("placed.yaml:2:1: a note"));
        Scene unplaced;
        unplaced.file = "unplaced.yaml";
        QCOMPARE(located(locateAt(unplaced, "cloth", "a note")), QString("unplaced.yaml: a note"));
    }

    // An error that leaves attach() names its component, however the plugin wrote it.
    void attachNamesTheComponent() {
        struct Case {
            const char* throws;
            const char* message;
            const char* parameter;
        };
        const Case cases[] = {
            {"fields", "t1.limit: is too small for this cloth", "limit"},
            {"prefixed", "t1.limit: is too small for this cloth", "limit"},
            {"bare", "t1: is too small for this cloth", ""},
            {"foreign", "somebody.else: is to blame", "else"},
            {"other", "t1: attaching thrower to the cloth failed: out of luck", ""},
        };
        for (const Case& c : cases) {
            Scene scene = throwerScene(c.throws, false);
            const ParameterError e = attachError(scene);
            QCOMPARE(QString(e.what()), QString(c.message));
            QCOMPARE(e.component(),
                     std::string(c.throws == std::string("foreign") ? "somebody" : "t1"));
            QCOMPARE(e.parameter(), std::string(c.parameter));
        }
    }

    // ... and is placed at the parameter when the file writes it, else at the component.
    void attachErrorsArePlacedInTheFile() {
        Scene written = throwerScene("fields", true);
        QCOMPARE(located(locateProblem(written, attachError(written))),
                 QString("thrower.yaml:5:54: t1.limit: is too small for this cloth"));
        Scene prefixed = throwerScene("prefixed", true);  // two characters more than "fields"
        QCOMPARE(located(locateProblem(prefixed, attachError(prefixed))),
                 QString("thrower.yaml:5:56: t1.limit: is too small for this cloth"));
        Scene defaulted = throwerScene("fields", false);
        QCOMPARE(located(locateProblem(defaulted, attachError(defaulted))),
                 QString("thrower.yaml:5:27: t1.limit: is too small for this cloth"));
    }

    void sceneProblemsSayWhatTheyConcern() {
        Scene scene;
        auto first = registry().create("thrower", ComponentKind::Constraint);
        auto second = registry().create("thrower", ComponentKind::Constraint);
        scene.insert(first);
        scene.insert(second);
        scene.events.push_back({1.0, "nobody", "nudge", {}});
        scene.events.push_back({2.0, "thrower", "shove", {}});
        const std::vector<SceneProblem> problems = scene.problems();
        QCOMPARE(problems.size(), std::size_t(4));

        QCOMPARE(problems[0].kind, SceneProblem::Kind::NoIntegrator);
        QCOMPARE(problems[0].message, std::string("the scene has no integrator"));
        QVERIFY(!problems[0].component && !problems[0].event);

        QCOMPARE(problems[1].kind, SceneProblem::Kind::DuplicateName);
        QCOMPARE(problems[1].message,
                 std::string("two components are named 'thrower'; give one a distinct `name:`"));
        QCOMPARE(problems[1].component, second.get());  // the later of the two

        QCOMPARE(problems[2].kind, SceneProblem::Kind::UnknownTarget);
        QCOMPARE(problems[2].event, std::optional<std::size_t>(0));
        QVERIFY(!problems[2].component);
        QVERIFY(QString::fromStdString(problems[2].message)
                    .startsWith("event at 1.000000 s names no component 'nobody'"));

        QCOMPARE(problems[3].kind, SceneProblem::Kind::UnknownAction);
        QCOMPARE(problems[3].event, std::optional<std::size_t>(1));
        QCOMPARE(problems[3].component, first.get());
        QCOMPARE(problems[3].message,
                 std::string("event at 2.000000 s: thrower has no action 'shove'; its actions are "
                             "nudge"));
    }
};

QTEST_GUILESS_MAIN(TestProblemLocation)
#include "test_problem_location.moc"
