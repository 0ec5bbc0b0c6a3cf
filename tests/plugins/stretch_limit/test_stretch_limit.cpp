// The stretch_limit plugin: after it runs no limited spring is longer than (1 + max_strain)
// rest lengths (float tolerance), ends move by their inverse masses (the centre of mass
// stays; a pinned end never moves), springs within the bound and springs of other kinds
// are left alone, velocities carry every displacement as dx / h, and a soft curtain held to
// 10 % in a running simulation stays within it.

#include "CreateComponent.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <QtTest>
#include <cmath>
#include <memory>
#include <random>

using namespace weft;
using test::create;

namespace {

constexpr Real kH = 0.01f;  // the substep given to project()

void projectOnce(Constraint& constraint, Cloth& cloth) {
    StepContext context;
    context.dt = kH;
    constraint.project(context, cloth);
}

// Largest length / rest length over the springs of a kind (all kinds when none is given).
double largestRatio(const Cloth& cloth, const SpringKind* kind = nullptr) {
    double ratio = 0;
    for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
        if (kind && cloth.springs.kind[s] != *kind) continue;
        const double l = (cloth.x[cloth.springs.j[s]] - cloth.x[cloth.springs.i[s]]).norm();
        ratio = std::max(ratio, l / double(cloth.springs.restLength[s]));
    }
    return ratio;
}

}  // namespace

class TestStretchLimit : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("stretch_limit").ends_with("weft_stretch_limit.so"));
        auto limit = create<Constraint>("stretch_limit");
        for (const Parameter& p : limit->params().all())
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(limit->params().getReal("max_strain"), 0.1);
        QCOMPARE(limit->params().getString("kinds"), std::string("all"));
        QVERIFY(limit->params().getInt("iterations") >= 1);
        QVERIFY_THROWS_EXCEPTION(ParameterError, limit->params().set("max_strain", -0.1));
    }

    // Masses 1 kg and 3 kg, 1.5 m apart on a spring of L0 = 1 m: shortened to 1.1 m, the
    // 0.4 m split 3 : 1 by inverse mass (0.3 m and 0.1 m), so the centre of mass stays.
    void endsMoveByInverseMass() {
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(1.5f, 0, 0), 3);
        cloth.springs.add(0, 1, 1.0f, 100, 0, SpringKind::Structural);
        auto limit = create<Constraint>("stretch_limit");
        projectOnce(*limit, cloth);
        QVERIFY((cloth.x[0] - Vec3(0.3f, 0, 0)).norm() < 1e-6f);
        QVERIFY((cloth.x[1] - Vec3(1.4f, 0, 0)).norm() < 1e-6f);
        // v = dx / h: 0.3 / 0.01 = 30 m/s and -0.1 / 0.01 = -10 m/s.
        QVERIFY((cloth.v[0] - Vec3(30, 0, 0)).norm() < 1e-3f);
        QVERIFY((cloth.v[1] - Vec3(-10, 0, 0)).norm() < 1e-3f);
    }

    // A pinned end stays; the free end goes the whole way. Both ends pinned: nothing moves.
    void pinnedEndsStay() {
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(0, -2, 0), 1);
        cloth.addParticle(Vec3(3, 0, 0), 1);
        cloth.springs.add(0, 1, 1.0f, 100, 0, SpringKind::Structural);
        cloth.springs.add(0, 2, 1.0f, 100, 0, SpringKind::Structural);
        cloth.pin(0);
        cloth.pin(2);
        auto limit = create<Constraint>("stretch_limit");
        projectOnce(*limit, cloth);
        QCOMPARE(cloth.x[0], Vec3(Vec3::Zero()));
        QCOMPARE(cloth.x[2], Vec3(3, 0, 0));
        QCOMPARE(cloth.v[0], Vec3(Vec3::Zero()));
        QVERIFY((cloth.x[1] - Vec3(0, -1.1f, 0)).norm() < 1e-6f);
    }

    // Springs within the bound, and springs of a kind left out, keep their ends exactly.
    void leavesWhatIsWithinTheBound() {
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(1.09f, 0, 0), 1);
        cloth.addParticle(Vec3(1.09f, 2, 0), 1);
        cloth.springs.add(0, 1, 1.0f, 100, 0, SpringKind::Structural);  // 9 % long
        cloth.springs.add(1, 2, 1.0f, 100, 0, SpringKind::Shear);       // 100 % long
        const Cloth before = cloth;
        auto limit = create<Constraint>("stretch_limit");
        limit->params().set("kinds", std::string("structural"));
        projectOnce(*limit, cloth);
        for (std::size_t p = 0; p < 3; ++p) {
            QCOMPARE(cloth.x[p], before.x[p]);
            QCOMPARE(cloth.v[p], before.v[p]);
        }
        limit->params().set("kinds", std::string("all"));
        projectOnce(*limit, cloth);
        QVERIFY(std::abs((cloth.x[2] - cloth.x[1]).norm() - 1.1f) < 1e-5f);
    }

    // A 12 x 12 grid under its pinned top row, every vertex thrown up to 0.6 spacings off its
    // place (springs up to twice their length): after one project() no spring is over the
    // bound beyond float tolerance, the top row has not moved, and each velocity changed by
    // exactly the displacement over h.
    void boundHoldsOnAMessyCloth() {
        Scene scene;
        GridSpec grid;
        grid.rows = grid.cols = 12;
        grid.width = grid.height = 1.1;
        scene.cloth.grid = grid;
        scene.integrator = create<Integrator>("semi_implicit_euler");
        Simulation simulation(scene);
        Cloth cloth = simulation.cloth();
        for (int c = 0; c < 12; ++c) cloth.pin(c);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> offset(-0.06f, 0.06f);
        for (std::size_t p = 12; p < cloth.particleCount(); ++p)
            cloth.x[p] += Vec3(offset(rng), offset(rng), offset(rng));
        const Cloth before = cloth;
        QVERIFY(largestRatio(cloth) > 1.5);
        auto limit = create<Constraint>("stretch_limit");
        limit->params().set("iterations", std::int64_t(500));
        projectOnce(*limit, cloth);
        const double ratio = largestRatio(cloth);
        qInfo("largest length / rest length %.3f before, %.6f after", largestRatio(before), ratio);
        QVERIFY(ratio <= 1.1 * (1 + 1e-5));
        for (int c = 0; c < 12; ++c) QCOMPARE(cloth.x[c], before.x[c]);
        double worst = 0, largest = 0;
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
            const Vec3 dx = cloth.x[p] - before.x[p];
            const Vec3 dv = cloth.v[p] - before.v[p];
            worst = std::max(worst, double((dv * kH - dx).norm()));
            largest = std::max(largest, double(dx.norm()));
        }
        qInfo("largest displacement %.4f m, |dv h - dx| at most %.2e m", largest, worst);
        // Both sum the same corrections, hundreds per particle over the sweeps; the
        // positions round each at their ~1 m scale (6e-8 m), the velocities do not.
        QVERIFY(largest > 0.01);
        QVERIFY(worst < 5e-4 * largest);
    }

    // A soft curtain (k = 100 N/m: its corner springs stretch by over 15 %) held by the default
    // stretch_limit in a running simulation: at every step's end no spring is more than
    // 10 % long (up to the convergence of the default sweeps, 0.1 % here).
    void holdsASoftCurtainInASimulation() {
        Scene scene;
        GridSpec grid;
        grid.rows = grid.cols = 16;
        scene.cloth.grid = grid;
        scene.cloth.structural.stiffness = 100;
        scene.cloth.shear.stiffness = 50;
        scene.cloth.bend.stiffness = 5;
        scene.integrator = create<Integrator>("semi_implicit_euler");
        scene.integrator->params().set("dt", 0.001);
        scene.integrator->params().set("damping_rate", 1.0);
        scene.forces.push_back(create<Force>("springs"));
        scene.forces.push_back(create<Force>("gravity"));
        auto pins = create<Constraint>("pins");
        pins->params().set("select", std::string("top_corners"));
        scene.constraints.push_back(pins);
        Simulation unlimited(scene);
        for (int s = 0; s < 2000; ++s) unlimited.step();
        const double soft = measure(unlimited.cloth()).maxStrain;
        qInfo("without the limit: max strain %.3f", soft);
        QVERIFY(soft > 0.15);

        scene.constraints.push_back(create<Constraint>("stretch_limit"));
        Simulation simulation(scene);
        double worst = 0;
        for (int s = 0; s < 2000; ++s) {
            simulation.step();
            worst = std::max(worst, largestRatio(simulation.cloth()) - 1);
        }
        qInfo("max strain without the limit %.3f, with it %.5f at worst", soft, worst);
        QVERIFY(worst <= 0.101);
        QVERIFY(isFinite(simulation.cloth()));
    }
};

QTEST_GUILESS_MAIN(TestStretchLimit)
#include "test_stretch_limit.moc"
