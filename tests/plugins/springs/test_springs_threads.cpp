// The springs plugin computes its forces per spring, then gathers them per particle on the
// step's threads. The result must be the seed's serial loop (f on i, -f on j, spring after
// spring, written with Eigen as the seed's formula reads) bit for bit, for any thread count,
// and must follow topology changes (torn springs, a different cloth of the same size) with
// or without a new attach.

#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Registry.h>

#include <QtTest>
#include <cstring>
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

// The seed's loop, as the springs plugin had it before it was split in passes.
std::vector<Vec3> serialSeedForces(const Cloth& cloth, Real kScale, Real cScale) {
    std::vector<Vec3> force(cloth.particleCount(), Vec3::Zero());
    const SpringArrays& s = cloth.springs;
    for (std::size_t e = 0; e < s.size(); ++e) {
        const Index a = s.i[e];
        const Index b = s.j[e];
        const Vec3 delta = cloth.x[b] - cloth.x[a];
        const Real length = delta.norm();
        if (!(length > Real(0))) continue;
        const Vec3 d = delta / length;
        const Real magnitude = kScale * s.stiffness[e] * (length - s.restLength[e]) +
                               cScale * s.damping[e] * (cloth.v[b] - cloth.v[a]).dot(d);
        const Vec3 f = magnitude * d;
        force[a] += f;
        force[b] -= f;
    }
    return force;
}

std::vector<Vec3> evaluate(Force& springs, Cloth& cloth, int threads) {
    Force* list[] = {&springs};
    StepContext context;
    context.dt = Real(0.001);
    context.threads = threads;
    context.forces = list;
    context.computeForces(cloth);
    return cloth.force;
}

bool sameBytes(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// Particles in a 1 m box with random velocities, springs between random distinct pairs
// (rest lengths from half to one and a half of the current length), and a few springs whose
// ends coincide. Large enough for the plugin to split both passes between threads.
Cloth randomCloth(std::mt19937& rng, int particles, int springs) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_real_distribution<float> positive(0.5f, 1.5f);
    std::uniform_int_distribution<int> pick(0, particles - 1);
    Cloth cloth;
    for (int p = 0; p < particles; ++p)
        cloth.addParticle(Vec3(unit(rng), unit(rng), unit(rng)), 0.01f);
    for (Vec3& v : cloth.v) v = Vec3(unit(rng), unit(rng), unit(rng));
    cloth.x[1] = cloth.x[0];
    cloth.springs.add(0, 1, 0.1f, 100.0f, 1.0f, SpringKind::Structural);
    while (cloth.springs.size() < std::size_t(springs)) {
        const Index a = pick(rng), b = pick(rng);
        if (a == b) continue;
        const Real length = (cloth.x[b] - cloth.x[a]).norm();
        cloth.springs.add(a, b, length * positive(rng), 1000.0f * positive(rng),
                          2.0f * positive(rng), SpringKind(pick(rng) % 3));
    }
    return cloth;
}

}  // namespace

class TestSpringsThreads : public QObject {
    Q_OBJECT
private slots:
    void matchesTheSerialLoopBitForBit() {
        auto springs = createSprings();
        springs->params().set("stiffness_scale", 1.25);
        springs->params().set("damping_scale", 0.75);
        std::mt19937 rng(42);
        Cloth cloth = randomCloth(rng, 6000, 40000);
        const std::vector<Vec3> expected = serialSeedForces(cloth, 1.25f, 0.75f);
        double largest = 0;
        for (const Vec3& f : expected) largest = std::max(largest, double(f.norm()));
        QVERIFY(largest > 1.0);  // forces worth comparing
        springs->attach(cloth);
        for (int threads : {1, 2, 3, 4})
            QVERIFY2(sameBytes(evaluate(*springs, cloth, threads), expected),
                     qPrintable(QString("%1 threads").arg(threads)));
    }

    // Tearing removes springs between steps without a new attach; so may any tool. The next
    // evaluation must use the springs as they are now.
    void followsRemovedSprings() {
        auto springs = createSprings();
        std::mt19937 rng(7);
        Cloth cloth = randomCloth(rng, 3000, 20000);
        springs->attach(cloth);
        QVERIFY(sameBytes(evaluate(*springs, cloth, 2), serialSeedForces(cloth, 1, 1)));
        for (int k = 0; k < 500; ++k)
            cloth.removeSpring(std::size_t(k * 37) % cloth.springs.size());
        QVERIFY(sameBytes(evaluate(*springs, cloth, 2), serialSeedForces(cloth, 1, 1)));
        QVERIFY(sameBytes(evaluate(*springs, cloth, 1), serialSeedForces(cloth, 1, 1)));
    }

    // Two cloths with the same particle and spring counts but different springs, evaluated in
    // turn by one component: each gets its own forces.
    void tellsSameSizedClothsApart() {
        auto springs = createSprings();
        std::mt19937 rng(11);
        Cloth first = randomCloth(rng, 2500, 15000);
        Cloth second = randomCloth(rng, 2500, 15000);
        QVERIFY(first.springs.i != second.springs.i);
        for (int round = 0; round < 2; ++round) {
            QVERIFY(sameBytes(evaluate(*springs, first, 2), serialSeedForces(first, 1, 1)));
            QVERIFY(sameBytes(evaluate(*springs, second, 2), serialSeedForces(second, 1, 1)));
        }
        // A copy shares its original's topology and forces.
        Cloth copy = first;
        QVERIFY(sameBytes(evaluate(*springs, copy, 2), serialSeedForces(first, 1, 1)));
    }
};

QTEST_GUILESS_MAIN(TestSpringsThreads)
#include "test_springs_threads.moc"
