// The pins plugin: pinned particles (invMass 0, own mass kept) hold still under gravity,
// release gives them their mass back and the cloth falls freely, the pin and unpin actions
// edit the list, `move` carries a pin to its target in `duration` at displacement/duration,
// the grid selectors name the right vertices, and bad indices or selectors are reported.

#include "CreateComponent.h"
#include "TestSupport.h"

#include <weft/ClothBuilder.h>
#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <algorithm>
#include <memory>
#include <set>

using namespace weft;
using test::create;

namespace {

// A rows x cols cloth of 10 g particles hanging in the xy plane, 1 m wide and 1 m tall,
// with the grid's springs, gravity and semi-implicit Euler without viscosity (so that the
// only damping is the springs').
Scene hangingScene(const Registry& registry, int rows, int cols, double dt) {
    Scene scene;
    GridSpec grid;
    grid.rows = rows;
    grid.cols = cols;
    grid.width = 1;
    grid.height = 1;
    grid.origin = Vec3d(-0.5, 0, 0);
    scene.cloth.grid = grid;
    scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
    scene.cloth.mass.value = 0.01;
    scene.integrator = create<Integrator>(registry, "semi_implicit_euler");
    scene.integrator->params().set("dt", dt);
    scene.integrator->params().set("viscosity", 1.0);
    scene.forces.push_back(create<Force>(registry, "gravity"));
    scene.forces.push_back(create<Force>(registry, "springs"));
    return scene;
}

Cloth gridCloth(int rows, int cols) {
    ClothSpec spec;
    GridSpec grid;
    grid.rows = rows;
    grid.cols = cols;
    spec.grid = grid;
    spec.mass.mode = MassSpec::Mode::PerVertex;
    spec.mass.value = 0.25;
    return buildCloth(spec, ".");
}

std::set<Index> pinnedSet(const Cloth& cloth) {
    std::set<Index> pinned;
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        if (cloth.isPinned(Index(p))) pinned.insert(Index(p));
    return pinned;
}

ActionArgs vertexArg(std::int64_t vertex) { return {{"vertex", vertex}}; }

}  // namespace

class TestPins : public QObject {
    Q_OBJECT
    std::unique_ptr<Registry> registry_;

private slots:
    void initTestCase() {
        registry_ = test::standardRegistry();
        const std::string origin = registry_->originOf("pins");
        QVERIFY2(origin.ends_with("weft_pins.so"), origin.c_str());
        for (const char* needed : {"semi_implicit_euler", "gravity", "springs"})
            QVERIFY2(registry_->find(needed), needed);
    }

    void declaresItsParametersAndActions() {
        auto pins = create<Constraint>(*registry_, "pins");
        for (const Parameter& p : pins->params().all()) {
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
            QVERIFY2(!p.spec.group.empty(), p.spec.name.c_str());
        }
        QCOMPARE(pins->params().getString("select"), std::string("none"));
        QVERIFY(pins->params().getIntList("vertices").empty());
        for (const char* action : {"release", "pin", "unpin", "move"})
            QVERIFY2(pins->findAction(action), action);
        const Action* move = pins->findAction("move");
        std::set<std::string> args;
        for (const ParamSpec& spec : move->args) args.insert(spec.name);
        const std::set<std::string> expected{"vertex", "offset", "target", "to_target", "duration"};
        QCOMPARE(args, expected);
    }

    // Top corners of a soft 5 x 5 cloth pinned, 0.5 s under gravity: the corners keep their
    // position exactly and stay at rest, while the rest of the cloth sags. Structural
    // springs of 20 N/m stretch by m g / k = 0.01 x 9.81 / 20 = 4.9 mm under one particle's
    // weight alone, so the bottom middle swings down by well over 1 cm.
    void pinnedParticlesDoNotMoveUnderGravity() {
        Scene scene = hangingScene(*registry_, 5, 5, 1e-3);
        scene.cloth.structural.stiffness = 20;
        scene.cloth.shear.stiffness = 10;
        scene.cloth.bend.stiffness = 1;
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("select", std::string("top_corners"));
        scene.constraints.push_back(pins);
        Simulation sim(scene);
        const Cloth start = sim.cloth();
        QCOMPARE(pinnedSet(start), (std::set<Index>{0, 4}));
        for (Index p : {0, 4}) QCOMPARE(start.mass[p], Real(0.01));  // own mass kept
        const Index middleBottom = 4 * 5 + 2;
        Real drop = 0;
        for (int s = 0; s < 500; ++s) {
            sim.step();
            drop = std::max(drop, start.x[middleBottom].y() - sim.cloth().x[middleBottom].y());
            for (Index p : {0, 4}) {
                QCOMPARE(sim.cloth().x[p], start.x[p]);
                QCOMPARE(sim.cloth().v[p], Vec3(Vec3::Zero()));
            }
        }
        qInfo("bottom middle dropped %.4f m while the pins stayed put", double(drop));
        QVERIFY(drop > 0.01f);
    }

    // Release after 0.3 s of hanging. From then on nothing holds the cloth, so its total
    // momentum changes by gravity alone (the springs' forces cancel in pairs):
    //     P(t2) - P(t1) = M g (t2 - t1),  M = 25 x 0.01 kg.
    // While pinned it did not (the pins took up the weight). A reset pins them again.
    void releasedPinsGetTheirMassBackAndFall() {
        Scene scene = hangingScene(*registry_, 5, 5, 1e-3);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("select", std::string("top_corners"));
        scene.constraints.push_back(pins);
        Simulation sim(scene);
        const auto momentum = [&] {
            Vec3d total = Vec3d::Zero();
            for (std::size_t p = 0; p < sim.cloth().particleCount(); ++p)
                total += double(sim.cloth().mass[p]) * sim.cloth().v[p].cast<double>();
            return total;
        };
        const double totalMass = 25 * 0.01, g = 9.81;
        Vec3d before = momentum();
        for (int s = 0; s < 300; ++s) sim.step();
        // Held: the weight's impulse M g t = 0.736 N s was (mostly) taken by the pins.
        QVERIFY(std::abs((momentum() - before).y() + totalMass * g * 0.3) > 0.1);

        ActionContext context{sim.cloth(), sim.time()};
        pins->invoke("release", context);
        for (Index p : {0, 4}) {
            QVERIFY(!sim.cloth().isPinned(p));
            QCOMPARE(sim.cloth().invMass[p], Real(1) / Real(0.01));
        }
        const Vec3 cornerAtRelease = sim.cloth().x[0];
        before = momentum();
        for (int s = 0; s < 200; ++s) sim.step();
        const Vec3d change = momentum() - before;
        // M g 0.2 s = 0.4905 N s downwards, nothing sideways.
        QVERIFY2(std::abs(change.y() + totalMass * g * 0.2) < 1e-4 * totalMass * g * 0.2,
                 qPrintable(QString::number(change.y(), 'g', 9)));
        QVERIFY(std::abs(change.x()) < 1e-5 && std::abs(change.z()) < 1e-5);
        QVERIFY(sim.cloth().x[0].y() < cornerAtRelease.y() - 0.1f);  // the corner fell

        sim.reset();
        QCOMPARE(pinnedSet(sim.cloth()), (std::set<Index>{0, 4}));
    }

    void pinAndUnpinActionsEditTheList() {
        Cloth cloth = gridCloth(3, 3);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("vertices", IntList{0});
        pins->attach(cloth);
        QCOMPARE(pinnedSet(cloth), (std::set<Index>{0}));

        ActionContext context{cloth, 0.0};
        cloth.v[4] = Vec3(1, 2, 3);
        std::uint64_t revision = pins->params().revision();
        pins->invoke("pin", context, vertexArg(4));
        QVERIFY(cloth.isPinned(4));
        QCOMPARE(cloth.v[4], Vec3(Vec3::Zero()));
        QCOMPARE(cloth.mass[4], Real(0.25));
        QCOMPARE(pins->params().getIntList("vertices"), (IntList{0, 4}));
        QVERIFY(pins->params().revision() > revision);

        revision = pins->params().revision();
        pins->invoke("unpin", context, vertexArg(0));
        QVERIFY(!cloth.isPinned(0));
        QCOMPARE(cloth.invMass[0], Real(4));  // 1 / 0.25 kg
        QCOMPARE(pins->params().getIntList("vertices"), (IntList{4}));
        QVERIFY(pins->params().revision() > revision);

        // The edited list is what a rebuilt cloth gets.
        Cloth fresh = gridCloth(3, 3);
        pins->attach(fresh);
        QCOMPARE(pinnedSet(fresh), (std::set<Index>{4}));

        // Not pinned by it, or not a vertex: refused, naming the vertex.
        try {
            pins->invoke("unpin", context, vertexArg(7));
            QFAIL("unpinning a free vertex was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).contains("vertex 7"), error.what());
        }
        try {
            pins->invoke("pin", context, vertexArg(9));
            QFAIL("pinning vertex 9 of 9 was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).contains("9 particles"), error.what());
        }
    }

    // Unpinning a vertex that a selector pinned spells the selection out as a list, so
    // that the edit survives the next attach.
    void unpinningASelectedVertexKeepsTheEdit() {
        Cloth cloth = gridCloth(3, 4);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("select", std::string("top_corners"));
        pins->attach(cloth);
        ActionContext context{cloth, 0.0};
        pins->invoke("unpin", context, vertexArg(3));
        QCOMPARE(pinnedSet(cloth), (std::set<Index>{0}));
        QCOMPARE(pins->params().getString("select"), std::string("none"));
        QCOMPARE(pins->params().getIntList("vertices"), (IntList{0}));
        Cloth fresh = gridCloth(3, 4);
        pins->attach(fresh);
        QCOMPARE(pinnedSet(fresh), (std::set<Index>{0}));
    }

    // A reattach after the list changed frees the vertices no longer named.
    void reattachFreesVerticesNoLongerListed() {
        Cloth cloth = gridCloth(3, 3);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("vertices", IntList{0, 2});
        pins->attach(cloth);
        pins->params().set("vertices", IntList{2, 8});
        pins->attach(cloth);
        QCOMPARE(pinnedSet(cloth), (std::set<Index>{2, 8}));
        QCOMPARE(cloth.invMass[0], Real(4));
    }

    // Vertex (r, c) = r cols + c, row 0 on top; on a 3 x 4 grid: top corners 0 and 3, top
    // row 0..3, corners 0, 3, 8, 11. A listed vertex adds to the selection.
    void selectorsNameGridVertices_data() {
        QTest::addColumn<QString>("select");
        QTest::addColumn<QList<int>>("expected");
        QTest::newRow("none") << "none" << QList<int>{5};
        QTest::newRow("top_corners") << "top_corners" << QList<int>{0, 3, 5};
        QTest::newRow("top_row") << "top_row" << QList<int>{0, 1, 2, 3, 5};
        QTest::newRow("corners") << "corners" << QList<int>{0, 3, 5, 8, 11};
    }
    void selectorsNameGridVertices() {
        QFETCH(QString, select);
        QFETCH(QList<int>, expected);
        Cloth cloth = gridCloth(3, 4);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("select", select.toStdString());
        pins->params().set("vertices", IntList{5});
        pins->attach(cloth);
        std::set<Index> want;
        for (int p : expected) want.insert(Index(p));
        QCOMPARE(pinnedSet(cloth), want);
    }

    void selectorOnANonGridClothIsRefused() {
        Cloth cloth;
        for (int p = 0; p < 4; ++p) cloth.addParticle(Vec3(Real(p), 0, 0), 1);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("select", std::string("top_row"));
        try {
            pins->attach(cloth);
            QFAIL("top_row on a cloth without rows was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).startsWith("pins.select"), error.what());
        }
        QVERIFY(pinnedSet(cloth).empty());
        // The same cloth with the vertices listed is fine.
        pins->params().set("select", std::string("none"));
        pins->params().set("vertices", IntList{3});
        pins->attach(cloth);
        QCOMPARE(pinnedSet(cloth), (std::set<Index>{3}));
    }

    // Vertex 9 of a 3 x 3 cloth (0 to 8): refused before anything is pinned, and the message
    // names the parameter, the index and the particle count.
    void outOfRangeVertexIsReported() {
        Cloth cloth = gridCloth(3, 3);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("vertices", IntList{1, 9});
        try {
            pins->attach(cloth);
            QFAIL("vertex 9 of 9 was accepted");
        } catch (const ParameterError& error) {
            const QString message = error.what();
            QVERIFY2(message.startsWith("pins.vertices"), error.what());
            QVERIFY2(message.contains("vertex 9"), error.what());
            QVERIFY2(message.contains("9 particles"), error.what());
        }
        QVERIFY(!cloth.isPinned(1));
    }

    // `move` of pin 0 by (0.3, 0, -0.2) m over 0.5 s at dt = 1 ms while the cloth hangs from
    // it: after step n the pin is at start + (n / 500) offset with velocity offset / 0.5 s =
    // (0.6, 0, -0.4) m/s; after 500 steps it is at start + offset and at rest, and stays.
    void moveFollowsTheLineAtConstantVelocity() {
        Scene scene = hangingScene(*registry_, 4, 4, 1e-3);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("select", std::string("top_corners"));
        scene.constraints.push_back(pins);
        Simulation sim(scene);
        for (int s = 0; s < 50; ++s) sim.step();

        const Vec3 start = sim.cloth().x[0];
        const Vec3 offset(0.3f, 0, -0.2f);
        const Vec3 velocity = offset / 0.5f;
        ActionContext context{sim.cloth(), sim.time()};
        pins->invoke("move", context,
                     {{"vertex", std::int64_t(0)},
                      {"offset", Vec3d(0.3, 0, -0.2)},
                      {"duration", 0.5}});
        const Vec3 otherPin = sim.cloth().x[3];
        for (int n = 1; n <= 500; ++n) {
            sim.step();
            const Vec3 expected = start + (Real(n) / 500) * offset;
            QVERIFY2((sim.cloth().x[0] - expected).norm() < 1e-5f, qPrintable(QString::number(n)));
            if (n < 500) QVERIFY((sim.cloth().v[0] - velocity).norm() < 1e-5f);
            QCOMPARE(sim.cloth().x[3], otherPin);  // the other pin stays
        }
        QVERIFY((sim.cloth().x[0] - (start + offset)).norm() < 1e-6f);
        QCOMPARE(sim.cloth().v[0], Vec3(Vec3::Zero()));
        for (int s = 0; s < 100; ++s) sim.step();
        QVERIFY((sim.cloth().x[0] - (start + offset)).norm() < 1e-6f);
        QCOMPARE(sim.cloth().v[0], Vec3(Vec3::Zero()));
    }

    // to_target: pin 3 to (1, 0.5, 0.25) in 0.25 s (250 steps of 1 ms); vertex -1 moves both
    // pins by the same offset; duration 0 jumps at once.
    void moveToTargetAndMoveAll() {
        Scene scene = hangingScene(*registry_, 4, 4, 1e-3);
        auto pins = create<Constraint>(*registry_, "pins");
        pins->params().set("select", std::string("top_corners"));
        scene.constraints.push_back(pins);
        Simulation sim(scene);
        const Vec3 target(1, 0.5f, 0.25f);
        const Vec3 start3 = sim.cloth().x[3];
        {
            ActionContext context{sim.cloth(), sim.time()};
            pins->invoke("move", context,
                         {{"vertex", std::int64_t(3)},
                          {"target", Vec3d(1, 0.5, 0.25)},
                          {"to_target", true},
                          {"duration", 0.25}});
        }
        for (int s = 0; s < 125; ++s) sim.step();
        QVERIFY((sim.cloth().x[3] - (start3 + target) / 2).norm() < 1e-5f);  // half way
        QVERIFY((sim.cloth().v[3] - (target - start3) / 0.25f).norm() < 1e-4f);
        for (int s = 0; s < 125; ++s) sim.step();
        QVERIFY((sim.cloth().x[3] - target).norm() < 1e-6f);

        const Vec3 a = sim.cloth().x[0], b = sim.cloth().x[3];
        ActionContext context{sim.cloth(), sim.time()};
        pins->invoke("move", context,
                     {{"vertex", std::int64_t(-1)}, {"offset", Vec3d(0, 0, 1)}, {"duration", 0.0}});
        QCOMPARE(sim.cloth().x[0], Vec3(a + Vec3(0, 0, 1)));
        QCOMPARE(sim.cloth().x[3], Vec3(b + Vec3(0, 0, 1)));
        sim.step();
        QCOMPARE(sim.cloth().x[0], Vec3(a + Vec3(0, 0, 1)));

        try {
            pins->invoke("move", context, {{"vertex", std::int64_t(5)}});
            QFAIL("moving a free vertex was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).contains("vertex 5"), error.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestPins)
#include "test_pins.moc"
