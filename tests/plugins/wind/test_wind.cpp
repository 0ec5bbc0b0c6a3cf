// The wind plugin: the same force on every free particle whatever its mass, the gust law
// F(t) = force + A sin(2 pi f t) force / |force| by hand, its determinism and amplitude.

#include "StepRig.h"
#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>

#include <Eigen/Geometry>
#include <QtTest>
#include <cmath>
#include <memory>

using namespace weft;

namespace {

using Rig = test::StepRig;

std::shared_ptr<Force> createWind() {
    return std::dynamic_pointer_cast<Force>(test::plugins().create("wind", ComponentKind::Force));
}

// Three particles of different masses, the middle one pinned.
Cloth threeParticles() {
    Cloth cloth;
    cloth.addParticle(Vec3(0, 0, 0), 0.1f);
    cloth.addParticle(Vec3(1, 0, 0), 1.0f);
    cloth.addParticle(Vec3(2, 0, 0), 3.0f);
    cloth.pin(1);
    return cloth;
}

std::vector<Vec3> forcesAt(Force& wind, double t) {
    Cloth cloth = threeParticles();
    Force* list[] = {&wind};
    StepContext context;
    context.time = t;
    context.forces = list;
    context.computeForces(cloth);
    return cloth.force;
}

}  // namespace

class TestWind : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("wind").ends_with("weft_wind.so"));
        auto wind = createWind();
        const ParameterSet& params = wind->params();
        for (const Parameter& p : params.all()) QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(params.getVec3("force"), Vec3d(0.002, 0, 0.0008));
        QCOMPARE(params.getReal("gust_amplitude"), 0.0);
        QCOMPARE(params.getReal("gust_frequency"), 0.5);
        QCOMPARE(params.find("force")->spec.unit, std::string("N"));
        QCOMPARE(params.find("gust_amplitude")->spec.unit, std::string("N"));
        QCOMPARE(params.find("gust_frequency")->spec.unit, std::string("Hz"));
    }

    // The seed adds the wind as a force: the same newtons on every free particle, none on a
    // pinned one, and nothing in the uniform acceleration.
    void steadyForceOnEveryFreeParticle() {
        auto wind = createWind();
        const std::vector<Vec3> f = forcesAt(*wind, 3.7);
        const Vec3 expected(0.002f, 0, 0.0008f);
        QCOMPARE(f[0], expected);
        QCOMPARE(f[1], Vec3(Vec3::Zero()));
        QCOMPARE(f[2], expected);
    }

    // force = (1, 2, 2) N (|force| = 3 N), A = 1.5 N, f = 0.5 Hz:
    // t = 0.5 s: sin(pi/2) = 1, F = (1, 2, 2)(1 + 1.5/3) = (1.5, 3, 3);
    // t = 1.5 s: sin(3 pi/2) = -1, F = (0.5, 1, 1); t = 1 s: sin(pi) = 0, F = (1, 2, 2).
    void gustByHand() {
        auto wind = createWind();
        wind->params().set("force", Vec3d(1, 2, 2));
        wind->params().set("gust_amplitude", 1.5);
        QVERIFY((forcesAt(*wind, 0.5)[0] - Vec3(1.5f, 3, 3)).norm() < 1e-6f);
        QVERIFY((forcesAt(*wind, 1.5)[2] - Vec3(0.5f, 1, 1)).norm() < 1e-6f);
        QVERIFY((forcesAt(*wind, 1.0)[0] - Vec3(1, 2, 2)).norm() < 1e-6f);
        QCOMPARE(forcesAt(*wind, 0.5)[1], Vec3(Vec3::Zero()));
    }

    // Same time, same force, to the bit, from the same instance and from a fresh one.
    void gustIsDeterministic() {
        auto first = createWind();
        auto second = createWind();
        for (auto& wind : {first, second}) {
            wind->params().set("force", Vec3d(0.3, 0.1, -0.2));
            wind->params().set("gust_amplitude", 0.25);
            wind->params().set("gust_frequency", 1.7);
        }
        for (double t : {0.0, 0.123, 1.0, 17.25}) {
            QCOMPARE(forcesAt(*first, t), forcesAt(*first, t));
            QCOMPARE(forcesAt(*first, t), forcesAt(*second, t));
        }
        QVERIFY(forcesAt(*first, 0.1) != forcesAt(*first, 0.2));
    }

    // Over one period the force stays along the steady direction and its length swings by
    // exactly +-A around |force|.
    void gustHasTheStatedAmplitude() {
        auto wind = createWind();
        const Vec3d steady(0.3, 0.1, -0.2);
        const double amplitude = 0.25, frequency = 1.7;
        wind->params().set("force", steady);
        wind->params().set("gust_amplitude", amplitude);
        wind->params().set("gust_frequency", frequency);
        double low = 1e9, high = -1e9;
        for (int s = 0; s < 1000; ++s) {
            const double t = s / (1000 * frequency);
            const Vec3d f = forcesAt(*wind, t)[0].cast<double>();
            QVERIFY(f.cross(steady).norm() < 1e-6);
            QVERIFY(f.dot(steady) > 0);
            low = std::min(low, f.norm() - steady.norm());
            high = std::max(high, f.norm() - steady.norm());
        }
        qInfo("|F| - |force| in [%.6f, %.6f] N, amplitude %.2f N", low, high, amplitude);
        QVERIFY(std::abs(high - amplitude) < 1e-5);
        QVERIFY(std::abs(low + amplitude) < 1e-5);
    }

    // No steady force, no direction: the gust alone blows nowhere.
    void noGustWithoutSteadyForce() {
        auto wind = createWind();
        wind->params().set("force", Vec3d(0, 0, 0));
        wind->params().set("gust_amplitude", 1.0);
        for (const Vec3& f : forcesAt(*wind, 0.5)) QCOMPARE(f, Vec3(Vec3::Zero()));
    }

    // The force becomes an acceleration F / m: after n steps of semi-implicit Euler from rest
    // a particle of mass m has v = n dt F / m (0.1 kg, F = (0.002, 0, 0.0008) N, 100 steps of
    // 0.01 s: v = (0.02, 0, 0.008) m/s).
    void accelerationIsForceOverMass() {
        Rig rig;
        rig.cloth.addParticle(Vec3(0, 0, 0), 0.1f);
        rig.addForce("wind");
        rig.useIntegrator("semi_implicit_euler", 0.01);
        rig.integrator->params().set("viscosity", 1.0);
        for (int n = 0; n < 100; ++n) rig.step();
        QVERIFY((rig.cloth.v[0] - Vec3(0.02f, 0, 0.008f)).norm() < 1e-6f);
    }
};

QTEST_GUILESS_MAIN(TestWind)
#include "test_wind.moc"
