// The aerodynamics' air, sampled through its AirFlow role: the gust law by hand; the
// turbulence the same bit for bit for the same seed (and the forces for any thread count),
// another for another seed; over a large box its mean is the mean wind within 2 % and its
// root mean square the stated intensity; its divergence, by sixth-order central differences,
// zero to rounding; coherent over the length scale and carried along by the wind; and the
// force on a small triangle at rest is the drag of the air sampled at its centroid.

#include "CreateComponent.h"
#include "TestSupport.h"

#include <weft/AirFlow.h>
#include <weft/Cloth.h>
#include <weft/ClothBuilder.h>
#include <weft/Force.h>
#include <weft/Roles.h>

#include <QtTest>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

using namespace weft;
using test::create;

namespace {

const Vec3d kWind(8, 0, 2);  // |wind| = 8.246 m/s

std::shared_ptr<Force> turbulentAir(double intensity = 0.3, int seed = 7) {
    auto air = create<Force>("aerodynamics");
    air->params().set("wind", kWind);
    air->params().set("turbulence", intensity);
    air->params().set("turbulence_length", 1.0);
    air->params().set("turbulence_time", 2.0);
    air->params().set("seed", std::int64_t(seed));
    return air;
}

const AirFlow& flowOf(const Force& air) {
    const AirFlow* flow = roleOf<AirFlow>(air);
    if (!flow) qFatal("aerodynamics takes no AirFlow role");
    return *flow;
}

// Points of a cubic lattice of `n`^3 points `spacing` apart, from `corner`.
std::vector<Vec3d> lattice(const Vec3d& corner, int n, double spacing) {
    std::vector<Vec3d> points;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) points.push_back(corner + spacing * Vec3d(i, j, k));
    return points;
}

// `count` points uniform in the cube of side `side` centred at the origin. Random rather than
// on a lattice, whose spacing a wavelength of the field could divide.
std::vector<Vec3d> randomPoints(int count, double side, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coordinate(-side / 2, side / 2);
    std::vector<Vec3d> points;
    for (int p = 0; p < count; ++p)
        points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    return points;
}

// du_a/dx_a by the sixth-order central difference
// (f(+3h) - 9 f(+2h) + 45 f(+h) - 45 f(-h) + 9 f(-2h) - f(-3h)) / (60 h).
double partial(const AirFlow& flow, const Vec3d& x, double t, int axis, double h) {
    static const double weights[] = {-1, 9, -45, 0, 45, -9, 1};
    double sum = 0;
    for (int s = -3; s <= 3; ++s) {
        if (s == 0) continue;
        Vec3d at = x;
        at[axis] += s * h;
        sum += weights[s + 3] * flow.airVelocity(at, t)[axis];
    }
    return sum / (60 * h);
}

}  // namespace

class TestWindField : public QObject {
    Q_OBJECT
private slots:
    // wind = (3, 4, 0) (|wind| = 5 m/s), A = 2 m/s, f = 0.5 Hz, no turbulence: the same
    // velocity everywhere, wind (1 + A sin(2 pi f t) / 5): (4.2, 5.6, 0) at t = 0.5 s,
    // (1.8, 2.4, 0) at t = 1.5 s, the wind itself at t = 1 s.
    void gustByHand() {
        auto air = create<Force>("aerodynamics");
        air->params().set("wind", Vec3d(3, 4, 0));
        air->params().set("gust_amplitude", 2.0);
        air->params().set("gust_frequency", 0.5);
        const AirFlow& flow = flowOf(*air);
        for (const Vec3d& x : {Vec3d(0, 0, 0), Vec3d(10, -3, 7)}) {
            QVERIFY((flow.airVelocity(x, 0.5) - Vec3d(4.2, 5.6, 0)).norm() < 1e-12);
            QVERIFY((flow.airVelocity(x, 1.5) - Vec3d(1.8, 2.4, 0)).norm() < 1e-12);
            QVERIFY((flow.airVelocity(x, 1.0) - Vec3d(3, 4, 0)).norm() < 1e-12);
        }
    }

    // No mean wind: no direction for the gust, no speed for the turbulence: still air.
    void noWindIsStillAir() {
        auto air = turbulentAir(0.5);
        air->params().set("wind", Vec3d(0, 0, 0));
        air->params().set("gust_amplitude", 2.0);
        for (const Vec3d& x : lattice(Vec3d(-2, -2, -2), 4, 1.3))
            QCOMPARE(flowOf(*air).airVelocity(x, 1.7), Vec3d(Vec3d::Zero()));
    }

    // The same seed: the same velocity to the bit, from two components and at any time;
    // another seed: another field.
    void sameSeedSameFieldBitForBit() {
        auto first = turbulentAir(0.3, 42), second = turbulentAir(0.3, 42),
             other = turbulentAir(0.3, 43);
        int differ = 0, points = 0;
        for (double t : {0.0, 0.37, 12.5, 600.0})
            for (const Vec3d& x : lattice(Vec3d(-3, -1, -2), 6, 0.9)) {
                const Vec3d a = flowOf(*first).airVelocity(x, t),
                            b = flowOf(*second).airVelocity(x, t);
                QVERIFY(std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0);
                if ((flowOf(*other).airVelocity(x, t) - a).norm() > 0.05 * kWind.norm()) ++differ;
                ++points;
            }
        qInfo("another seed differs by more than 5 %% of the wind at %d of %d points", differ,
              points);
        QVERIFY(differ > points * 8 / 10);
    }

    // The forces of a turbulent wind on a 40 x 40 cloth (3042 triangles, split between
    // threads) are the same bits on 1, 2 and 3 threads.
    void forcesAreTheSameOnAnyThreadCount() {
        auto air = turbulentAir(0.4, 5);
        air->params().set("lift_coefficient", 0.7);
        GridSpec grid;
        grid.rows = grid.cols = 40;
        Cloth cloth = buildGridGeometry(grid);
        assignMasses(cloth, MassSpec{});
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> jitter(-0.5f, 0.5f);
        for (Vec3& v : cloth.v) v = Vec3(jitter(rng), jitter(rng), jitter(rng));
        cloth.pin(0);
        std::vector<std::vector<Vec3>> results;
        for (int threads : {1, 2, 3}) {
            Cloth copy = cloth;
            Force* list[] = {air.get()};
            StepContext context;
            context.time = 2.25;
            context.threads = threads;
            context.forces = list;
            context.computeForces(copy);
            results.push_back(copy.force);
        }
        for (std::size_t r = 1; r < results.size(); ++r)
            QVERIFY(std::memcmp(results[r].data(), results[0].data(),
                                results[0].size() * sizeof(Vec3)) == 0);
        QCOMPARE(results[0][0], Vec3(Vec3::Zero()));  // pinned
    }

    // Over a box of 48 length scales (10^4 random points, at three times) the mean velocity is the
    // mean wind within 2 % of its speed, and the root mean square of each component of u - wind is
    // the intensity times the speed, 0.3 * 8.246 = 2.474 m/s, within 10 %.
    void meanIsTheWindAndSpreadIsTheIntensity() {
        auto air = turbulentAir(0.3, 11);
        const AirFlow& flow = flowOf(*air);
        const std::vector<Vec3d> points = randomPoints(10000, 48, 1);
        for (double t : {0.0, 3.7, 50.0}) {
            Vec3d mean = Vec3d::Zero();
            double square = 0;
            for (const Vec3d& x : points) {
                const Vec3d u = flow.airVelocity(x, t);
                mean += u;
                square += (u - kWind).squaredNorm();
            }
            mean /= double(points.size());
            const double rms = std::sqrt(square / (3 * double(points.size())));
            const double meanError = (mean - kWind).norm() / kWind.norm();
            qInfo("t = %.1f s: mean (%.4f, %.4f, %.4f) m/s, off by %.2f %%; rms %.4f m/s "
                  "(expected %.4f)",
                  t, mean.x(), mean.y(), mean.z(), 100 * meanError, rms, 0.3 * kWind.norm());
            QVERIFY(meanError < 0.02);
            QVERIFY(std::abs(rms / (0.3 * kWind.norm()) - 1) < 0.1);
        }
    }

    // Curl noise has no divergence. Sixth-order central differences with h = L / 1000 leave
    // a truncation error of about (k h)^6 / 140 ~ 3e-14 and a rounding error of about
    // 1e-16 / (k h) ~ 1e-14 of the velocity gradient; the divergence must be within 1e-10
    // of the gradient, while each of its three terms is of the gradient's own size.
    void divergenceIsZeroToRounding() {
        auto air = turbulentAir(0.5, 3);
        const AirFlow& flow = flowOf(*air);
        std::mt19937 rng(17);
        std::uniform_real_distribution<double> coordinate(-5, 5);
        const double h = 1e-3;
        double worstDivergence = 0, largestTerm = 0;
        for (int s = 0; s < 100; ++s) {
            const Vec3d x(coordinate(rng), coordinate(rng), coordinate(rng));
            const double t = 0.1 * s;
            double divergence = 0;
            for (int a = 0; a < 3; ++a) {
                const double term = partial(flow, x, t, a, h);
                divergence += term;
                largestTerm = std::max(largestTerm, std::abs(term));
            }
            worstDivergence = std::max(worstDivergence, std::abs(divergence));
        }
        qInfo("largest |du_a/dx_a| %.4g 1/s, largest |div u| %.3g 1/s (ratio %.2g)", largestTerm,
              worstDivergence, worstDivergence / largestTerm);
        QVERIFY(largestTerm > 1.0);  // 0.5 * 8.246 m/s over eddies of a metre: several 1/s
        QVERIFY(worstDivergence < 1e-10 * largestTerm);
    }

    // Spatially coherent: the turbulent velocity at points L / 50 apart is nearly the same,
    // at points 20 L apart unrelated (32 modes leave a correlation of about 1/8 at random
    // there; 0.4 is three times that). Carried by the wind: with eddies that change over 20 s,
    // a quarter of a second later they are 2 m downwind (Taylor's frozen turbulence), so
    // u(x + wind dt, t + dt) is far closer to u(x, t) than u(x, t + dt) is.
    void coherentInSpaceAndCarriedByTheWind() {
        auto air = turbulentAir(0.3, 23);
        air->params().set("turbulence_time", 20.0);
        const AirFlow& flow = flowOf(*air);
        const auto correlation = [&](const Vec3d& offset, double dt, bool carried) {
            double product = 0, square = 0;
            for (const Vec3d& x : randomPoints(3000, 40, 2)) {
                const Vec3d a = flow.airVelocity(x, 1.0) - kWind;
                const Vec3d at = x + offset + (carried ? Vec3d(dt * kWind) : Vec3d(Vec3d::Zero()));
                const Vec3d b = flow.airVelocity(at, 1.0 + dt) - kWind;
                product += a.dot(b);
                square += 0.5 * (a.squaredNorm() + b.squaredNorm());
            }
            return product / square;
        };
        const double near = correlation(Vec3d(0.02, 0, 0), 0, false);
        const double far = correlation(Vec3d(0, 20, 0), 0, false);
        const double carried = correlation(Vec3d::Zero(), 0.25, true);
        const double fixedPoint = correlation(Vec3d::Zero(), 0.25, false);
        qInfo("correlation: 0.02 m %.3f, 20 m %.3f; after 0.25 s carried %.3f, in place %.3f", near,
              far, carried, fixedPoint);
        QVERIFY(near > 0.98);
        QVERIFY(std::abs(far) < 0.4);
        QVERIFY(carried > 0.95);
        QVERIFY(carried > fixedPoint + 0.3);
    }

    // The force follows the field: a small triangle at rest facing z, centred at c, feels
    // 1/2 rho C_d A |n . u| |u| u (v_rel = -u, u the air's velocity at c), computed here
    // from the sampled velocity.
    void forceIsTheDragOfTheSampledAir() {
        auto air = turbulentAir(0.6, 9);
        const AirFlow& flow = flowOf(*air);
        const double t = 4.5;
        for (const Vec3d& c : {Vec3d(0.3, 1.2, -0.4), Vec3d(-2, 0.5, 3)}) {
            Cloth cloth;
            const double s = 0.01;
            const Vec3d a = c + Vec3d(-s, -s, 0), b = c + Vec3d(2 * s, -s, 0),
                        d = c + Vec3d(-s, 2 * s, 0);
            cloth.addParticle(a.cast<Real>(), 0.01f);
            cloth.addParticle(b.cast<Real>(), 0.01f);
            cloth.addParticle(d.cast<Real>(), 0.01f);
            cloth.triangles.add(0, 1, 2);
            Force* list[] = {air.get()};
            StepContext context;
            context.time = t;
            context.forces = list;
            context.computeForces(cloth);
            const Vec3d centroid = (cloth.x[0] + cloth.x[1] + cloth.x[2]).cast<double>() / 3;
            const Vec3d u = flow.airVelocity(centroid, t);
            const double area = 0.5 * 9 * s * s;
            const Vec3d expected = 0.5 * 1.225 * area * std::abs(u.z()) * u;
            const Vec3d got = 3 * cloth.force[0].cast<double>();
            qInfo(
                "u = (%.3f, %.3f, %.3f) m/s: F = (%.4g, %.4g, %.4g) N, expected (%.4g, %.4g, %.4g)",
                u.x(), u.y(), u.z(), got.x(), got.y(), got.z(), expected.x(), expected.y(),
                expected.z());
            QVERIFY((got - expected).norm() < 1e-4 * expected.norm());
        }
    }
};

QTEST_GUILESS_MAIN(TestWindField)
#include "test_wind_field.moc"
