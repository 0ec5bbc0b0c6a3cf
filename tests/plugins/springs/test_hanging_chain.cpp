// A hanging chain at rest against statics. N = 10 free masses of m = 0.1 kg hang in a line
// under a pinned top particle, joined by springs of k = 1000 N/m; the spring s-th from the
// top carries the weight of the N - s + 1 masses below it, (N - s + 1) m g, so it stretches
// by (N - s + 1) m g / k and the chain by (m g / k) N (N + 1) / 2 = 0.000981 (55) = 5.3955 cm.
// The top spring carries N m g = 9.81 N.

#include "StepRig.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cmath>
#include <memory>

using namespace weft;

namespace {

using Rig = test::StepRig;

constexpr int kMasses = 10;
constexpr double kMass = 0.1, kStiffness = 1000, kRest = 0.1, kG = 9.81;

// Highest chain frequency ~ 2 sqrt(k / m) = 200 rad/s, so dt = 1 ms is well inside the
// stability bound w dt < 2. The lowest, 2 sqrt(k / m) sin(pi / (2 (2N + 1))) = 14.9 rad/s, is
// underdamped by damping_rate 10 1/s and decays as e^(-5 t): after 4 s by e^-20 = 2e-9.
constexpr double kDt = 0.001;
constexpr int kSteps = 4000;

std::shared_ptr<Integrator> dampedIntegrator() {
    auto integrator =
        std::dynamic_pointer_cast<Integrator>(test::plugins().create("semi_implicit_euler",
                                                                     ComponentKind::Integrator));
    integrator->params().set("dt", kDt);
    integrator->params().set("damping_rate", 10.0);
    return integrator;
}

// Checks the chain whose particles, top first, are top, top + stride, ...
void checkStatics(const Cloth& cloth, Index top, Index stride) {
    const double unit = kMass * kG / kStiffness;
    const double expected = unit * kMasses * (kMasses + 1) / 2;
    const Index bottom = top + stride * kMasses;
    const double elongation = double(cloth.x[top].y() - cloth.x[bottom].y()) - kMasses * kRest;
    double worstSpring = 0;
    for (int s = 1; s <= kMasses; ++s) {
        const Index a = top + stride * (s - 1), b = top + stride * s;
        const double stretch = double((cloth.x[b] - cloth.x[a]).norm()) - kRest;
        worstSpring = std::max(worstSpring, std::abs(stretch / ((kMasses - s + 1) * unit) - 1));
    }
    const double topLength = (cloth.x[top + stride] - cloth.x[top]).norm();
    const double topTension = kStiffness * (topLength - kRest);
    double fastest = 0;
    for (int s = 0; s <= kMasses; ++s)
        fastest = std::max(fastest, double(cloth.v[top + stride * s].norm()));
    qInfo("elongation %.4f cm (expected %.4f cm, error %.3f %%), top spring %.4f N "
          "(expected 9.81 N), worst spring stretch error %.3f %%, fastest particle %.1e m/s",
          100 * elongation, 100 * expected, 100 * std::abs(elongation / expected - 1), topTension,
          100 * worstSpring, fastest);
    QVERIFY(std::abs(elongation / expected - 1) < 0.005);
    QVERIFY(std::abs(topTension / (kMasses * kMass * kG) - 1) < 0.005);
    QVERIFY(worstSpring < 0.005);
    QVERIFY(fastest < 1e-3);  // from about 1 m/s while it settles
    // Straight down: no sideways drift.
    QVERIFY(std::abs(cloth.x[bottom].x() - cloth.x[top].x()) < 1e-5f);
}

}  // namespace

class TestHangingChain : public QObject {
    Q_OBJECT
private slots:
    // The chain assembled by hand, at rest length, released from there.
    void assembledByHand() {
        Rig rig;
        for (int p = 0; p <= kMasses; ++p)
            rig.cloth.addParticle(Vec3(0, Real(-kRest * p), 0), Real(kMass));
        for (int s = 0; s < kMasses; ++s)
            rig.cloth.springs.add(s, s + 1, Real(kRest), Real(kStiffness), 0,
                                  SpringKind::Structural);
        rig.cloth.pin(0);
        rig.addForce("springs");
        rig.addForce("gravity");
        rig.integrator = dampedIntegrator();
        for (int n = 0; n < kSteps; ++n) rig.step();
        checkStatics(rig.cloth, 0, 1);
    }

    // The same through a scene and a Simulation: an 11 x 2 grid with its own springs
    // switched off and the chains authored as `springs.list`, `vertex_mass` 0.1 kg, the top
    // pair pinned. Two chains side by side, each checked.
    void builtFromASceneWithAuthoredSprings() {
        Scene scene;
        GridSpec grid;
        grid.rows = kMasses + 1;
        grid.cols = 2;
        grid.width = 0.5;
        grid.height = kRest * kMasses;  // rows kRest apart
        grid.origin = Vec3d(0, 0, 0);
        scene.cloth.grid = grid;
        scene.cloth.structural.enabled = false;
        scene.cloth.shear.enabled = false;
        scene.cloth.bend.enabled = false;
        for (int r = 0; r < kMasses; ++r)
            for (int c = 0; c < 2; ++c) {
                AuthoredSpring spring;
                spring.i = gridIndex(grid, r, c);
                spring.j = gridIndex(grid, r + 1, c);
                spring.stiffness = kStiffness;
                spring.restLength = kRest;
                scene.cloth.springList.push_back(spring);
            }
        scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
        scene.cloth.mass.value = kMass;
        scene.integrator = dampedIntegrator();
        for (const char* type : {"springs", "gravity"})
            scene.forces.push_back(std::dynamic_pointer_cast<Force>(
                test::plugins().create(type, ComponentKind::Force)));
        Simulation simulation(scene);
        QCOMPARE(simulation.cloth().springs.size(), std::size_t(2 * kMasses));
        simulation.cloth().pin(gridIndex(grid, 0, 0));
        simulation.cloth().pin(gridIndex(grid, 0, 1));
        for (int n = 0; n < kSteps; ++n) simulation.step();
        checkStatics(simulation.cloth(), gridIndex(grid, 0, 0), grid.cols);
        checkStatics(simulation.cloth(), gridIndex(grid, 0, 1), grid.cols);
    }
};

QTEST_GUILESS_MAIN(TestHangingChain)
#include "test_hanging_chain.moc"
