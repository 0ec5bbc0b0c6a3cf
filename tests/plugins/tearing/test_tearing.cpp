// The tearing plugin: a spring tears only once longer than ratio x rest length, the
// triangles that had it as an edge go with it, cloth.removedSprings counts the tears, the
// `kinds` filter spares non-structural springs, and a hanging chain whose load grows slowly
// tears at its top spring (which carries N m g) at the load that statics predicts.

#include "CreateComponent.h"
#include "TestSupport.h"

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
#include <utility>

using namespace weft;
using test::create;

namespace {

void postStepOnce(Constraint& constraint, Cloth& cloth) {
    StepContext context;
    context.dt = 0.01f;
    constraint.postStep(context, cloth);
}

std::set<std::pair<Index, Index>> springPairs(const Cloth& cloth) {
    std::set<std::pair<Index, Index>> pairs;
    for (std::size_t s = 0; s < cloth.springs.size(); ++s)
        pairs.insert(std::minmax(cloth.springs.i[s], cloth.springs.j[s]));
    return pairs;
}

std::set<std::array<Index, 3>> triangleSet(const Cloth& cloth) {
    return {cloth.triangles.v.begin(), cloth.triangles.v.end()};
}

// The unit square 0 (0, 0), 1 (1, 0), 2 (1, 1), 3 (0, 1) as triangles (0, 1, 2) and
// (0, 2, 3), with its four sides and the diagonal 0-2 as springs at their length, and a
// fifth particle 4 at (2, 0) joined to 0 by a bend spring, also at its length (2 m).
Cloth square() {
    Cloth cloth;
    cloth.addParticle(Vec3(0, 0, 0), 1);
    cloth.addParticle(Vec3(1, 0, 0), 1);
    cloth.addParticle(Vec3(1, 1, 0), 1);
    cloth.addParticle(Vec3(0, 1, 0), 1);
    cloth.addParticle(Vec3(2, 0, 0), 1);
    cloth.triangles.add(0, 1, 2);
    cloth.triangles.add(0, 2, 3);
    const auto add = [&](Index a, Index b, SpringKind kind) {
        cloth.springs.add(a, b, (cloth.x[b] - cloth.x[a]).norm(), 1000, 0, kind);
    };
    add(0, 1, SpringKind::Structural);
    add(1, 2, SpringKind::Structural);
    add(2, 3, SpringKind::Structural);
    add(3, 0, SpringKind::Structural);
    add(0, 2, SpringKind::Shear);
    add(0, 4, SpringKind::Bend);
    return cloth;
}

// Sets the rest length of spring (a, b) so that its current length is `ratio` times it.
void setStretch(Cloth& cloth, Index a, Index b, Real ratio) {
    for (std::size_t s = 0; s < cloth.springs.size(); ++s)
        if (std::minmax(cloth.springs.i[s], cloth.springs.j[s]) == std::minmax(a, b))
            cloth.springs.restLength[s] = (cloth.x[b] - cloth.x[a]).norm() / ratio;
}

}  // namespace

class TestTearing : public QObject {
    Q_OBJECT
    std::unique_ptr<Registry> registry_;

private slots:
    void initTestCase() {
        registry_ = test::standardRegistry();
        const std::string origin = registry_->originOf("tearing");
        QVERIFY2(origin.ends_with("weft_tearing.so"), origin.c_str());
        for (const char* needed : {"semi_implicit_euler", "gravity", "springs", "pins"})
            QVERIFY2(registry_->find(needed), needed);
    }

    void declaresItsParameters() {
        auto tearing = create<Constraint>(*registry_, "tearing");
        QCOMPARE(tearing->params().getReal("ratio"), 1.5);
        QCOMPARE(tearing->params().getString("kinds"), std::string("all"));
        for (const Parameter& p : tearing->params().all()) {
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
            QVERIFY2(!p.spec.group.empty(), p.spec.name.c_str());
        }
    }

    void ratioMustExceedOne() {
        auto tearing = create<Constraint>(*registry_, "tearing");
        QVERIFY_EXCEPTION_THROWN(tearing->params().set("ratio", 0.5), ParameterError);
        tearing->params().set("ratio", 1.0);
        Cloth cloth = square();
        try {
            tearing->attach(cloth);
            QFAIL("a ratio of 1 was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).startsWith("tearing.ratio"), error.what());
        }
    }

    // Pairs of particles 1 m apart whose springs are stretched to 0.99 and 1.01 of the
    // tearing ratio (rest 1 / (0.99 ratio) and 1 / (1.01 ratio)), and one compressed to
    // half its rest length: only the 1.01 one tears.
    void tearsOnlyPastTheRatio_data() {
        QTest::addColumn<double>("ratio");
        QTest::newRow("default 1.5") << 1.5;
        QTest::newRow("1.1") << 1.1;
        QTest::newRow("3") << 3.0;
    }
    void tearsOnlyPastTheRatio() {
        QFETCH(double, ratio);
        Cloth cloth;
        for (int pair = 0; pair < 3; ++pair) {
            cloth.addParticle(Vec3(0, Real(pair), 0), 1);
            cloth.addParticle(Vec3(1, Real(pair), 0), 1);
        }
        cloth.springs.add(0, 1, Real(1 / (0.99 * ratio)), 1000, 0, SpringKind::Structural);
        cloth.springs.add(2, 3, Real(1 / (1.01 * ratio)), 1000, 0, SpringKind::Structural);
        cloth.springs.add(4, 5, 2, 1000, 0, SpringKind::Structural);
        auto tearing = create<Constraint>(*registry_, "tearing");
        tearing->params().set("ratio", ratio);
        tearing->attach(cloth);
        postStepOnce(*tearing, cloth);
        QCOMPARE(springPairs(cloth), (std::set<std::pair<Index, Index>>{{0, 1}, {4, 5}}));
        QCOMPARE(cloth.removedSprings, std::size_t(1));
        postStepOnce(*tearing, cloth);  // nothing more to tear
        QCOMPARE(cloth.removedSprings, std::size_t(1));
        QCOMPARE(cloth.springs.size(), std::size_t(2));
    }

    // On the square: tearing the diagonal 0-2 (stretched to 1.6 > 1.5) takes both triangles
    // (both have edge 0-2); tearing the side 0-1 takes only (0, 1, 2); tearing the bend
    // spring 0-4, which is no triangle's edge, takes none.
    void removesTheTrianglesAlongATornSpring() {
        auto tearing = create<Constraint>(*registry_, "tearing");
        {
            Cloth cloth = square();
            setStretch(cloth, 0, 2, 1.6f);
            tearing->attach(cloth);
            postStepOnce(*tearing, cloth);
            QVERIFY(!springPairs(cloth).count({0, 2}));
            QCOMPARE(cloth.springs.size(), std::size_t(5));
            QVERIFY(cloth.triangles.empty());
            QCOMPARE(cloth.removedSprings, std::size_t(1));
        }
        {
            Cloth cloth = square();
            setStretch(cloth, 0, 1, 1.6f);
            tearing->attach(cloth);
            postStepOnce(*tearing, cloth);
            QVERIFY(!springPairs(cloth).count({0, 1}));
            QCOMPARE(triangleSet(cloth), (std::set<std::array<Index, 3>>{{0, 2, 3}}));
        }
        {
            Cloth cloth = square();
            setStretch(cloth, 0, 4, 1.6f);
            setStretch(cloth, 2, 3, 1.6f);
            tearing->attach(cloth);
            postStepOnce(*tearing, cloth);
            QCOMPARE(cloth.removedSprings, std::size_t(2));
            QCOMPARE(springPairs(cloth),
                     (std::set<std::pair<Index, Index>>{{0, 1}, {1, 2}, {0, 3}, {0, 2}}));
            QCOMPARE(triangleSet(cloth), (std::set<std::array<Index, 3>>{{0, 1, 2}}));
            QVERIFY(cloth.checkConsistency().empty());
        }
    }

    // Every spring of the square over-stretched: `all` tears all six and both triangles;
    // `structural` tears the four sides only, leaving the shear diagonal and the bend spring.
    void kindsStructuralSparesTheOthers() {
        auto tearing = create<Constraint>(*registry_, "tearing");
        for (const char* kinds : {"all", "structural"}) {
            Cloth cloth = square();
            for (Real& rest : cloth.springs.restLength) rest /= 2;
            tearing->params().set("kinds", std::string(kinds));
            tearing->attach(cloth);
            postStepOnce(*tearing, cloth);
            if (std::string(kinds) == "all") {
                QVERIFY(cloth.springs.empty());
                QCOMPARE(cloth.removedSprings, std::size_t(6));
            } else {
                QCOMPARE(springPairs(cloth), (std::set<std::pair<Index, Index>>{{0, 2}, {0, 4}}));
                QCOMPARE(cloth.removedSprings, std::size_t(4));
            }
            QVERIFY(cloth.triangles.empty());
        }
    }

    // A chain of N = 10 masses of m = 0.1 kg joined by springs of k = 1000 N/m and rest
    // L = 0.1 m, hung from a pin, with gravity raised slowly from 0 to 9.81 m/s² over 4 s
    // (damped so that it follows statics). Spring s from the top carries (N - s + 1) m g,
    // so the top one, with N m g, stretches most: N m g / k. With ratio 1.08 it tears when
    //     N m g / k = 0.08 L,   g = 0.08 k L / (N m) = 8.0 m/s²,
    // while the second carries 9 m g and is at 1 + 9 m g / (k L) = 1.072 then. Half way,
    // at g = 4, statics gives a total elongation (m g / k) N (N + 1) / 2 = 2.2 cm.
    //
    // The chain is column 0 of an 11 x 2 grid (row spacing 0.1 m) with the scene's own
    // springs; column 1, without springs, is pinned out of the way.
    void hangingChainTearsAtTheTop() {
        Scene scene;
        GridSpec grid;
        grid.rows = 11;
        grid.cols = 2;
        grid.width = 0.05;
        grid.height = 1.0;
        grid.origin = Vec3d(0, 0, 0);
        scene.cloth.grid = grid;
        scene.cloth.structural.enabled = false;
        scene.cloth.shear.enabled = false;
        scene.cloth.bend.enabled = false;
        for (int r = 0; r < 10; ++r)
            scene.cloth.springList.push_back(AuthoredSpring{2 * r, 2 * r + 2, 1000, 0.1, 1.0});
        scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
        scene.cloth.mass.value = 0.1;
        const double dt = 1e-3;
        scene.integrator = create<Integrator>(*registry_, "semi_implicit_euler");
        scene.integrator->params().set("dt", dt);
        scene.integrator->params().set("damping_rate", 2.0);
        auto gravity = create<Force>(*registry_, "gravity");
        scene.forces.push_back(gravity);
        scene.forces.push_back(create<Force>(*registry_, "springs"));
        auto pins = create<Constraint>(*registry_, "pins");
        IntList pinned{0};
        for (int r = 0; r < 11; ++r) pinned.push_back(2 * r + 1);
        pins->params().set("vertices", pinned);
        scene.constraints.push_back(pins);
        auto tearing = create<Constraint>(*registry_, "tearing");
        tearing->params().set("ratio", 1.08);
        scene.constraints.push_back(tearing);
        Simulation sim(scene);
        QCOMPARE(sim.cloth().triangles.size(), std::size_t(20));

        const double ramp = 9.81 / 4.0;  // m/s² per second
        double gAtTear = -1;
        bool checkedHalfWay = false;
        for (int s = 0; s < 4000 && gAtTear < 0; ++s) {
            const double g = ramp * sim.time();
            gravity->params().set("g", Vec3d(0, -g, 0));
            if (!checkedHalfWay && g >= 4.0) {
                checkedHalfWay = true;
                const double elongation = -1.0 - double(sim.cloth().x[20].y());
                const double expected = 0.1 * g / 1000 * 55;
                qInfo("g = %.3f: total elongation %.5f m, statics %.5f m", g, elongation, expected);
                QVERIFY(std::abs(elongation - expected) < 0.02 * expected);
            }
            sim.step();
            if (sim.cloth().removedSprings > 0) gAtTear = g;
        }
        qInfo("the first spring tore at g = %.4f m/s^2 (statics: 8.0)", gAtTear);
        QVERIFY(gAtTear > 0);
        QVERIFY(std::abs(gAtTear - 8.0) < 0.02 * 8.0);
        QCOMPARE(sim.cloth().removedSprings, std::size_t(1));
        QVERIFY(!springPairs(sim.cloth()).count({0, 2}));  // the top spring
        // Its triangle (0, 2, 3) went with it; (0, 3, 1) does not use edge 0-2.
        QCOMPARE(sim.cloth().triangles.size(), std::size_t(19));
        QVERIFY(!triangleSet(sim.cloth()).count({0, 2, 3}));

        // The chain now falls free and slack: nothing else tears.
        for (int s = 0; s < 300; ++s) sim.step();
        QCOMPARE(sim.cloth().removedSprings, std::size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestTearing)
#include "test_tearing.moc"
