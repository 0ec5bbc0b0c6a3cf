// xpbd's per-particle stages over flat arrays (ParticleSteps.h), compiled into the test as the
// plugin compiles them: the prediction and the velocities from the motion give, to the bit,
// what the formulas give one particle at a time, for free and pinned particles, over ranges
// that start and end inside the kernels' blocks, and leave every particle outside the range
// as it was.

#include "ParticleSteps.h"

#include <QtTest>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

using namespace weft;
using namespace weft::xpbd;

namespace {

struct Particles {
    std::vector<Real> invMass;
    std::vector<Vec3> force, x, v, previous;
};

Particles randomParticles(std::mt19937& random, std::size_t n) {
    std::uniform_real_distribution<double> value(-3, 3), mass(0.1, 10);
    const auto vector = [&] {
        return Vec3(Real(value(random)), Real(value(random)), Real(value(random)));
    };
    Particles particles;
    for (std::size_t p = 0; p < n; ++p) {
        // About one in seven pinned.
        particles.invMass.push_back(random() % 7 == 0 ? Real(0) : Real(1 / mass(random)));
        particles.force.push_back(vector());
        particles.x.push_back(vector());
        particles.v.push_back(vector());
        particles.previous.push_back(vector());
    }
    return particles;
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b, std::size_t& at) {
    for (at = 0; at < a.size(); ++at)
        for (int k = 0; k < 3; ++k)
            if (std::bit_cast<std::uint32_t>(a[at][k]) != std::bit_cast<std::uint32_t>(b[at][k]))
                return false;
    return true;
}

}  // namespace

class ParticleStepsTest : public QObject {
    Q_OBJECT

private slots:
    void theStagesGiveTheFormulasToTheBit() {
        std::mt19937 random(3);
        const std::size_t n = 1000;
        const Real h = Real(1.0 / 480), scale = Real(479.7);
        const Vec3 g(Real(0.1), Real(-9.81), Real(0.3));
        const std::pair<std::size_t, std::size_t> ranges[] = {{0, n},
                                                              {3, 70},
                                                              {64, 128},
                                                              {130, 131},
                                                              {500, 999}};
        for (const auto& [begin, end] : ranges) {
            const Particles start = randomParticles(random, n);

            Particles expected = start, flat = start;
            for (std::size_t p = begin; p < end; ++p) {
                expected.previous[p] = expected.x[p];
                if (expected.invMass[p] == Real(0)) {
                    expected.v[p].setZero();
                    continue;
                }
                expected.v[p] += h * (expected.invMass[p] * expected.force[p] + g);
                expected.x[p] += h * expected.v[p];
            }
            predictParticles(h, g, flat.invMass.data(), flat.force.data(), flat.x.data(),
                             flat.v.data(), flat.previous.data(), begin, end);
            std::size_t at = 0;
            QVERIFY2(sameBits(flat.x, expected.x, at), qPrintable(QString("x of %1").arg(at)));
            QVERIFY2(sameBits(flat.v, expected.v, at), qPrintable(QString("v of %1").arg(at)));
            QVERIFY2(sameBits(flat.previous, expected.previous, at),
                     qPrintable(QString("previous of %1").arg(at)));

            expected = start;
            flat = start;
            for (std::size_t p = begin; p < end; ++p)
                if (expected.invMass[p] != Real(0))
                    expected.v[p] = (expected.x[p] - expected.previous[p]) * scale;
            velocitiesFromMotion(scale, flat.invMass.data(), flat.x.data(), flat.previous.data(),
                                 flat.v.data(), begin, end);
            QVERIFY2(sameBits(flat.v, expected.v, at), qPrintable(QString("v of %1").arg(at)));
            QVERIFY2(sameBits(flat.x, start.x, at), qPrintable(QString("x of %1").arg(at)));
        }
    }
};

QTEST_GUILESS_MAIN(ParticleStepsTest)
#include "test_particle_steps.moc"
