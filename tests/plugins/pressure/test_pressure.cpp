// The pressure force on closed cloths, against values worked out by hand: a sphere of radius
// r under an overpressure p is pushed out by p 4 pi r^2 in all (summed magnitudes) within 1 %,
// radially, with no net force; an ideal gas pushes by n R T / V - p_outside with the volume
// measured here; slack cloth filled with an ideal gas settles at V = n R T / p_outside, and
// twice the gas gives twice the volume; faces turned in work as faces turned out; pinned
// corners take nothing; an open or inconsistently turned mesh is refused naming the
// component, and a surface that tearing opens stops the run.

#include "CreateComponent.h"
#include "StepRig.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/ClothBuilder.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Parameter.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>

using namespace weft;
using test::create;

namespace {

// An icosphere: the icosahedron's 20 faces split `levels` times into four, every vertex
// pushed onto the sphere of radius r about the origin; faces counter-clockwise seen from
// outside. Level 4: 2562 vertices, 5120 triangles. Mass `mass` spread by lumped area.
Cloth icosphere(double r, int levels, double mass = 1.0) {
    const double g = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec3d> points = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                 {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                 {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    std::vector<std::array<Index, 3>> faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10},
                                               {0, 10, 11}, {1, 5, 9},  {5, 11, 4}, {11, 10, 2},
                                               {10, 7, 6},  {7, 1, 8},  {3, 9, 4},  {3, 4, 2},
                                               {3, 2, 6},   {3, 6, 8},  {3, 8, 9},  {4, 9, 5},
                                               {2, 4, 11},  {6, 2, 10}, {8, 6, 7},  {9, 8, 1}};
    for (Vec3d& p : points) p.normalize();
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<Index, Index>, Index> middles;
        const auto middle = [&](Index a, Index b) {
            const auto key = std::minmax(a, b);
            const auto found = middles.find(key);
            if (found != middles.end()) return found->second;
            points.push_back((points[a] + points[b]).normalized());
            const Index m = Index(points.size() - 1);
            middles[key] = m;
            return m;
        };
        std::vector<std::array<Index, 3>> finer;
        for (const auto& [a, b, c] : faces) {
            const Index ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            finer.push_back({a, ab, ca});
            finer.push_back({b, bc, ab});
            finer.push_back({c, ca, bc});
            finer.push_back({ab, bc, ca});
        }
        faces = finer;
    }
    Cloth cloth;
    for (const Vec3d& p : points) cloth.addParticle((r * p).cast<Real>(), 1.0f);
    for (const auto& [a, b, c] : faces) cloth.triangles.add(a, b, c);
    MassSpec spec;
    spec.value = mass;
    assignMasses(cloth, spec);
    return cloth;
}

void evaluate(Force& force, Cloth& cloth) {
    Force* list[] = {&force};
    StepContext context;
    context.dt = Real(1e-3);
    context.forces = list;
    context.computeForces(cloth);
}

// Measured here, not by the plugin: the divergence theorem over the triangles, and their area.
double volumeOf(const Cloth& cloth) {
    double sixTimes = 0;
    for (const auto& [a, b, c] : cloth.triangles.v)
        sixTimes += cloth.x[a].cast<double>().dot(
            cloth.x[b].cast<double>().cross(cloth.x[c].cast<double>()));
    return sixTimes / 6;
}
double areaOf(const Cloth& cloth) {
    double area = 0;
    for (const auto& [a, b, c] : cloth.triangles.v)
        area += 0.5 * (cloth.x[b] - cloth.x[a])
                          .cast<double>()
                          .cross((cloth.x[c] - cloth.x[a]).cast<double>())
                          .norm();
    return area;
}

double summedMagnitudes(const Cloth& cloth) {
    double sum = 0;
    for (const Vec3& f : cloth.force) sum += double(f.norm());
    return sum;
}

// A slack sphere (no springs) of radius 0.3 m and 10 kg filled with `nrt` of ideal gas
// against p_outside = 100 Pa, on semi-implicit Euler (dt = 1 ms) with linear air drag of
// 0.2 N s/m per corner, for `seconds`: its volume at the end and its largest corner speed.
std::pair<double, double> settledIdealGas(double nrt, double seconds) {
    test::StepRig rig;
    rig.cloth = icosphere(0.3, 3, 10.0);
    auto gas = rig.addForce("pressure");
    gas->params().set("model", std::string("ideal_gas"));
    gas->params().set("outside_pressure", 100.0);
    gas->params().set("nrt", nrt);
    gas->attach(rig.cloth);
    rig.addForce("air_drag")->params().set("coefficient", 0.2);
    rig.useIntegrator("semi_implicit_euler", 1e-3);
    rig.integrator->params().set("viscosity", 1.0);
    const long steps = std::lround(seconds / 1e-3);
    for (long s = 0; s < steps; ++s) rig.step();
    double fastest = 0;
    for (const Vec3& v : rig.cloth.v) fastest = std::max(fastest, double(v.norm()));
    return {volumeOf(rig.cloth), fastest};
}

}  // namespace

class TestPressure : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("pressure").ends_with("weft_pressure.so"));
        auto pressure = create<Force>("pressure");
        const ParameterSet& params = pressure->params();
        for (const Parameter& p : params.all()) QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(params.getString("model"), std::string("overpressure"));
        QCOMPARE(params.find("pressure")->spec.unit, std::string("Pa"));
        QCOMPARE(params.find("nrt")->spec.unit, std::string("J"));
        QCOMPARE(params.getReal("outside_pressure"), 101325.0);
        QVERIFY_THROWS_EXCEPTION(ParameterError, pressure->params().set("nrt", -1.0));
        QVERIFY_THROWS_EXCEPTION(ParameterError, pressure->params().set("outside_pressure", -1.0));
        QVERIFY_THROWS_EXCEPTION(ParameterError,
                                 pressure->params().set("pressure",
                                                        std::numeric_limits<double>::infinity()));
    }

    // r = 0.5 m, p = 1000 Pa: p 4 pi r^2 = 3141.59 N outward in all. The inscribed polyhedron
    // has a little less area than the sphere, and each corner's force sums its triangles'
    // nearly parallel normals: within 1 %. Every corner's force points out along its radius,
    // and the forces of a closed surface cancel.
    void sphereIsPushedOutByPressureTimesArea() {
        auto pressure = create<Force>("pressure");
        pressure->params().set("pressure", 1000.0);
        for (int levels : {3, 4}) {
            Cloth cloth = icosphere(0.5, levels);
            pressure->attach(cloth);
            evaluate(*pressure, cloth);
            const double expected = 1000 * 4 * std::numbers::pi * 0.25;
            const double total = summedMagnitudes(cloth);
            Vec3d net = Vec3d::Zero();
            double worstAngle = 0;
            for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
                net += cloth.force[p].cast<double>();
                const Vec3d radial = cloth.x[p].cast<double>().normalized();
                const Vec3d f = cloth.force[p].cast<double>().normalized();
                worstAngle = std::max(worstAngle, std::acos(std::clamp(radial.dot(f), -1.0, 1.0)));
            }
            qInfo("%zu vertices: summed |f| = %.3f N, p 4 pi r^2 = %.3f N (%.3f %%); |net| %.2g N; "
                  "worst angle to the radius %.3f deg",
                  cloth.particleCount(), total, expected, 100 * (total / expected - 1), net.norm(),
                  worstAngle * 180 / std::numbers::pi);
            QVERIFY(std::abs(total / expected - 1) < 0.01);
            QVERIFY(net.norm() < 1e-4 * total);
            QVERIFY(worstAngle * 180 / std::numbers::pi < 2);
        }
    }

    // Faces turned inward: the volume is negative, the plugin notices, and the forces are the
    // same outward ones.
    void facesTurnedInsideWorkAlike() {
        auto pressure = create<Force>("pressure");
        pressure->params().set("pressure", 250.0);
        Cloth out = icosphere(0.3, 2);
        Cloth in = out;
        for (auto& t : in.triangles.v) std::swap(t[1], t[2]);
        QVERIFY(volumeOf(in) < 0);
        pressure->attach(out);
        evaluate(*pressure, out);
        pressure->attach(in);
        evaluate(*pressure, in);
        QCOMPARE(in.force, out.force);
        QVERIFY(out.force[0].dot(out.x[0]) > 0);
    }

    // ideal_gas: p_inside = n R T / V. With n R T = 30 J and p_outside = 100 Pa on a sphere of
    // radius 0.4 m (V and the area measured here from the triangles), every corner is pushed
    // by (30 / V - 100) Pa times a third of its triangles' areas: summed over the surface,
    // within the 1 % of the corners' nearly parallel normals. With nrt 0 the amount is taken
    // from the starting volume and `pressure`: (p_outside + pressure) V_0, which pushes by
    // exactly `pressure` at the start.
    void idealGasPushesByAmountOverVolume() {
        auto gas = create<Force>("pressure");
        gas->params().set("model", std::string("ideal_gas"));
        gas->params().set("outside_pressure", 100.0);
        gas->params().set("nrt", 30.0);
        Cloth cloth = icosphere(0.4, 3);
        gas->attach(cloth);
        evaluate(*gas, cloth);
        const double v = volumeOf(cloth), area = areaOf(cloth);
        const double expected = (30 / v - 100) * area;
        qInfo("V = %.5f m^3: overpressure %.3f Pa, summed |f| %.3f N, expected %.3f N", v,
              30 / v - 100, summedMagnitudes(cloth), expected);
        QVERIFY(std::abs(summedMagnitudes(cloth) / expected - 1) < 0.01);

        gas->params().set("nrt", 0.0);
        gas->params().set("pressure", 40.0);
        gas->attach(cloth);
        evaluate(*gas, cloth);
        const double start = summedMagnitudes(cloth);
        QVERIFY(std::abs(start / (40 * area) - 1) < 0.01);
        // Squeezed to 0.9 of its radius, the same gas is at (140 V_0 / V) Pa inside.
        for (Vec3& x : cloth.x) x *= 0.9f;
        evaluate(*gas, cloth);
        const double squeezed = (140 / std::pow(0.9, 3) - 100) * areaOf(cloth);
        QVERIFY(std::abs(summedMagnitudes(cloth) / squeezed - 1) < 0.01);
    }

    // Slack cloth (no springs) filled with an ideal gas settles where the gas's pressure
    // equals the outside one: V = n R T / p_outside. With p_outside = 100 Pa, n R T = 40 J
    // gives 0.4 m^3 and 80 J gives 0.8 m^3: twice the gas, twice the volume. The sphere starts
    // smaller (0.11 m^3), inflates, swings about its rest volume (a breathing mode of about
    // 0.5 s) and comes to rest under the drag.
    void idealGasVolumeDoublesWithTheGas() {
        const auto [single, singleSpeed] = settledIdealGas(40, 4.0);
        const auto [twice, twiceSpeed] = settledIdealGas(80, 4.0);
        qInfo("n R T = 40 J: V = %.5f m^3 (0.4), corners below %.2g m/s; 80 J: V = %.5f m^3 "
              "(0.8), below %.2g m/s; ratio %.5f",
              single, singleSpeed, twice, twiceSpeed, twice / single);
        QVERIFY(singleSpeed < 1e-3 && twiceSpeed < 1e-3);
        QVERIFY(std::abs(single / 0.4 - 1) < 0.01);
        QVERIFY(std::abs(twice / 0.8 - 1) < 0.01);
        QVERIFY(std::abs(twice / single - 2) < 0.02);
    }

    // A pinned corner takes no force; the others keep theirs.
    void pinnedCornersTakeNothing() {
        auto pressure = create<Force>("pressure");
        Cloth cloth = icosphere(0.5, 2);
        pressure->attach(cloth);
        evaluate(*pressure, cloth);
        const std::vector<Vec3> free = cloth.force;
        cloth.pin(3);
        evaluate(*pressure, cloth);
        for (std::size_t p = 0; p < cloth.particleCount(); ++p)
            QCOMPARE(cloth.force[p], p == 3 ? Vec3(Vec3::Zero()) : free[p]);
    }

    // An open cloth (a grid: its border has one triangle per edge) and a closed one with a
    // face turned over are refused when the simulation attaches the component, with an
    // error that names it, so that front ends point at it in the scene file.
    void openOrMisturnedMeshesAreRefused() {
        Scene scene;
        scene.cloth.grid = GridSpec{};
        scene.integrator = create<Integrator>("semi_implicit_euler");
        scene.forces.push_back(create<Force>("pressure"));
        try {
            Simulation simulation(scene);
            QFAIL("a grid under pressure was accepted");
        } catch (const ParameterError& e) {
            qInfo("%s", e.what());
            QCOMPARE(e.component(), std::string("pressure"));
            QVERIFY(
                std::string(e.what()).starts_with("pressure: the cloth is not a closed surface"));
            QVERIFY(std::string(e.what()).find("124 edges border a single triangle") !=
                    std::string::npos);
        }
        auto pressure = create<Force>("pressure");
        Cloth misturned = icosphere(0.5, 1);
        std::swap(misturned.triangles.v[7][1], misturned.triangles.v[7][2]);
        QVERIFY_THROWS_EXCEPTION(ParameterError, pressure->attach(misturned));
        try {
            pressure->attach(misturned);
        } catch (const ParameterError& e) {
            QVERIFY(std::string(e.what()).find("not oriented consistently") != std::string::npos);
        }
    }

    // Tearing removes a triangle: the surface is open, and the next evaluation stops the run
    // with an error naming the component.
    void aSurfaceOpenedWhileRunningStopsTheRun() {
        auto pressure = create<Force>("pressure");
        pressure->setName("balloon");
        Cloth cloth = icosphere(0.5, 2);
        pressure->attach(cloth);
        evaluate(*pressure, cloth);
        cloth.triangles.remove(5);
        try {
            evaluate(*pressure, cloth);
            QFAIL("an open surface was pushed on");
        } catch (const SimulationError& e) {
            qInfo("%s", e.what());
            QVERIFY(std::string(e.what()).find("balloon") != std::string::npos);
            QVERIFY(std::string(e.what()).find("no longer closed") != std::string::npos);
        }
    }
};

QTEST_GUILESS_MAIN(TestPressure)
#include "test_pressure.moc"
