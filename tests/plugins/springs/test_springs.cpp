// The springs plugin: the force is minus the gradient of the spring energy 1/2 k (l - L0)^2
// (central finite differences in double), obeys Newton's third law and conserves angular
// momentum, its damping follows c ((vj - vi) . d) d, and both scales multiply their term.

#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Registry.h>

#include <Eigen/Geometry>
#include <QtTest>
#include <cmath>
#include <memory>
#include <random>

using namespace weft;

namespace {

std::shared_ptr<Force> createSprings() {
    auto force =
        std::dynamic_pointer_cast<Force>(test::plugins().create("springs", ComponentKind::Force));
    if (!force) qFatal("the springs plugin did not give a Force");
    return force;
}

// Forces on the cloth after one evaluation through a step context, as integrators run it.
std::vector<Vec3> evaluate(Force& springs, Cloth& cloth) {
    Force* list[] = {&springs};
    StepContext context;
    context.dt = Real(0.001);
    context.forces = list;
    context.computeForces(cloth);
    return cloth.force;
}

// 8 particles in a 1 m box, 16 springs between random distinct pairs with random k, c and
// rest lengths from half to one and a half of the current length, so that springs are
// stretched and compressed.
Cloth randomCloth(std::mt19937& rng, bool withVelocities) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_real_distribution<float> positive(0.5f, 1.5f);
    std::uniform_int_distribution<int> pick(0, 7);
    Cloth cloth;
    for (int p = 0; p < 8; ++p)
        cloth.addParticle(Vec3(unit(rng), unit(rng), unit(rng)), 0.1f * positive(rng));
    if (withVelocities)
        for (Vec3& v : cloth.v) v = Vec3(unit(rng), unit(rng), unit(rng));
    while (cloth.springs.size() < 16) {
        const Index a = pick(rng), b = pick(rng);
        if (a == b) continue;
        const Real length = (cloth.x[b] - cloth.x[a]).norm();
        cloth.springs.add(a, b, length * positive(rng), 1000.0f * positive(rng),
                          withVelocities ? 2.0f * positive(rng) : 0.0f, SpringKind::Structural);
    }
    return cloth;
}

// The energy sum 1/2 k (l - L0)^2, in double, from positions given in double.
double springEnergy(const Cloth& cloth, const std::vector<Vec3d>& x) {
    double energy = 0;
    for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
        const double l = (x[cloth.springs.j[s]] - x[cloth.springs.i[s]]).norm();
        const double stretch = l - double(cloth.springs.restLength[s]);
        energy += 0.5 * double(cloth.springs.stiffness[s]) * stretch * stretch;
    }
    return energy;
}

}  // namespace

class TestSprings : public QObject {
    Q_OBJECT
private slots:
    void comesFromItsPluginFile() {
        const std::string origin = test::plugins().originOf("springs");
        QVERIFY2(origin.ends_with("weft_springs.so"), origin.c_str());
        auto springs = createSprings();
        for (const Parameter& p : springs->params().all())
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(springs->params().getReal("stiffness_scale"), 1.0);
        QCOMPARE(springs->params().getReal("damping_scale"), 1.0);
        QVERIFY_THROWS_EXCEPTION(ParameterError, springs->params().set("stiffness_scale", -1.0));
    }

    // By hand: ends 2 m apart along x, L0 = 1 m, k = 10 N/m, c = 2 N s/m, vj - vi = (3, 5, 0):
    // Hooke 10 (2 - 1) = 10 N, damping 2 (3) = 6 N along d = +x, so (16, 0, 0) N on i and
    // (-16, 0, 0) N on j; the y velocity is across the spring and does not count.
    void handComputedSpring() {
        auto springs = createSprings();
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(2, 0, 0), 1);
        cloth.v[1] = Vec3(3, 5, 0);
        cloth.springs.add(0, 1, 1.0f, 10.0f, 2.0f, SpringKind::Structural);
        const std::vector<Vec3> f = evaluate(*springs, cloth);
        QVERIFY((f[0] - Vec3(16, 0, 0)).norm() < 1e-5f);
        QVERIFY((f[1] - Vec3(-16, 0, 0)).norm() < 1e-5f);
    }

    // f_p = -dE/dx_p. Central differences of the double-precision energy at the float
    // positions, h = 1e-6 m: truncation error ~ h^2 |E'''|, far below the float rounding of
    // the force (~1e-7 relative), so 1e-4 of the largest force is a safe bound.
    void forceIsMinusTheEnergyGradient() {
        auto springs = createSprings();
        std::mt19937 rng(20240601);
        for (int trial = 0; trial < 20; ++trial) {
            Cloth cloth = randomCloth(rng, false);
            const std::vector<Vec3> f = evaluate(*springs, cloth);

            std::vector<Vec3d> x(cloth.particleCount());
            for (std::size_t p = 0; p < x.size(); ++p) x[p] = cloth.x[p].cast<double>();
            QVERIFY(std::abs(*springs->potentialEnergy(cloth) - springEnergy(cloth, x)) <=
                    1e-5 * springEnergy(cloth, x));

            double largest = 0;
            for (const Vec3& fp : f) largest = std::max(largest, double(fp.norm()));
            QVERIFY(largest > 1.0);  // a configuration with nothing to check proves nothing
            const double h = 1e-6;
            double worst = 0;
            for (std::size_t p = 0; p < x.size(); ++p) {
                for (int c = 0; c < 3; ++c) {
                    std::vector<Vec3d> plus = x, minus = x;
                    plus[p][c] += h;
                    minus[p][c] -= h;
                    const double gradient =
                        (springEnergy(cloth, plus) - springEnergy(cloth, minus)) / (2 * h);
                    worst = std::max(worst, std::abs(double(f[p][c]) + gradient));
                }
            }
            QVERIFY2(worst <= 1e-4 * largest,
                     qPrintable(QString("trial %1: |f + grad E| = %2 N, largest force %3 N")
                                    .arg(trial)
                                    .arg(worst)
                                    .arg(largest)));
        }
    }

    // Every spring pushes its ends equally and oppositely along the line joining them: the
    // forces sum to zero and so do their moments about the origin, damping included.
    void newtonsThirdLaw() {
        auto springs = createSprings();
        std::mt19937 rng(7);
        for (int trial = 0; trial < 20; ++trial) {
            Cloth cloth = randomCloth(rng, true);
            const std::vector<Vec3> f = evaluate(*springs, cloth);
            Vec3d sum = Vec3d::Zero(), moment = Vec3d::Zero();
            double magnitude = 0;
            for (std::size_t p = 0; p < f.size(); ++p) {
                sum += f[p].cast<double>();
                moment += cloth.x[p].cast<double>().cross(f[p].cast<double>());
                magnitude += f[p].cast<double>().norm();
            }
            QVERIFY(magnitude > 1.0);
            QVERIFY2(sum.norm() <= 1e-6 * magnitude, qPrintable(QString::number(sum.norm())));
            QVERIFY2(moment.norm() <= 1e-6 * magnitude, qPrintable(QString::number(moment.norm())));
        }
    }

    // With the stiffness scaled to zero only damping remains: on i, c ((vj - vi) . d) d.
    void dampingFollowsItsDefinition() {
        auto springs = createSprings();
        springs->params().set("stiffness_scale", 0.0);
        std::mt19937 rng(99);
        Cloth cloth = randomCloth(rng, true);
        const std::vector<Vec3> f = evaluate(*springs, cloth);
        std::vector<Vec3d> expected(cloth.particleCount(), Vec3d::Zero());
        for (std::size_t s = 0; s < cloth.springs.size(); ++s) {
            const Index a = cloth.springs.i[s], b = cloth.springs.j[s];
            const Vec3d d = (cloth.x[b] - cloth.x[a]).cast<double>().normalized();
            const double closing = (cloth.v[b] - cloth.v[a]).cast<double>().dot(d);
            const Vec3d fs = double(cloth.springs.damping[s]) * closing * d;
            expected[a] += fs;
            expected[b] -= fs;
        }
        double scale = 0;
        for (const Vec3d& e : expected) scale = std::max(scale, e.norm());
        QVERIFY(scale > 0.1);
        for (std::size_t p = 0; p < f.size(); ++p)
            QVERIFY2((f[p].cast<double>() - expected[p]).norm() <= 1e-5 * scale,
                     qPrintable(QString("particle %1").arg(p)));
    }

    // The force is k-term + c-term; each scale multiplies its own term only.
    void scalesMultiplyTheirTerms() {
        auto springs = createSprings();
        std::mt19937 rng(3);
        const Cloth original = randomCloth(rng, true);
        auto forcesWith = [&](double kScale, double cScale) {
            springs->params().set("stiffness_scale", kScale);
            springs->params().set("damping_scale", cScale);
            Cloth cloth = original;
            return evaluate(*springs, cloth);
        };
        const std::vector<Vec3> hooke = forcesWith(1, 0);
        const std::vector<Vec3> damping = forcesWith(0, 1);
        const std::vector<Vec3> both = forcesWith(1, 1);
        const std::vector<Vec3> scaled = forcesWith(2.5, 3);
        double scale = 0;
        for (const Vec3& f : both) scale = std::max(scale, double(f.norm()));
        for (std::size_t p = 0; p < both.size(); ++p) {
            QVERIFY((both[p] - (hooke[p] + damping[p])).norm() <= 1e-5 * scale);
            QVERIFY((scaled[p] - (2.5f * hooke[p] + 3.0f * damping[p])).norm() <= 1e-5 * scale);
        }
        Cloth cloth = original;
        springs->params().set("stiffness_scale", 2.5);
        std::vector<Vec3d> x(cloth.particleCount());
        for (std::size_t p = 0; p < x.size(); ++p) x[p] = cloth.x[p].cast<double>();
        QVERIFY(std::abs(*springs->potentialEnergy(cloth) - 2.5 * springEnergy(cloth, x)) <=
                1e-5 * springEnergy(cloth, x));
    }

    // Coincident ends have no direction: the spring adds nothing rather than NaN.
    void zeroLengthSpringIsSkipped() {
        auto springs = createSprings();
        Cloth cloth;
        cloth.addParticle(Vec3(1, 1, 1), 1);
        cloth.addParticle(Vec3(1, 1, 1), 1);
        cloth.v[1] = Vec3(0, 1, 0);
        cloth.springs.add(0, 1, 0.5f, 100.0f, 1.0f, SpringKind::Structural);
        const std::vector<Vec3> f = evaluate(*springs, cloth);
        QCOMPARE(f[0], Vec3(Vec3::Zero()));
        QCOMPARE(f[1], Vec3(Vec3::Zero()));
    }
};

QTEST_GUILESS_MAIN(TestSprings)
#include "test_springs.moc"
