// The tutorial's vortex force: its parameters as declared, the force at hand-placed points
// worked out by hand for each profile, the fade along the axis, the sink, the reverse
// action, the refusals, and over many points the invariants of a swirl (no force along the
// axis, none towards it without the sink, a size that follows the profile formula).

#include "TutorialRegistry.h"

#include <weft/Cloth.h>
#include <weft/Force.h>

#include <QtTest>
#include <cmath>
#include <memory>
#include <vector>

using namespace weft;

namespace {

std::shared_ptr<Force> createVortex() {
    return tutorial::test::create<Force>("vortex", ComponentKind::Force);
}

// The forces on free particles of 1 kg at the given points (pinned ones last, if any).
std::vector<Vec3> forcesAt(Force& force, const std::vector<Vec3>& points,
                           const std::vector<Vec3>& pinned = {}) {
    Cloth cloth;
    for (const Vec3& p : points) cloth.addParticle(p, 1);
    for (const Vec3& p : pinned) cloth.pin(cloth.addParticle(p, 1));
    force.attach(cloth);
    Force* list[] = {&force};
    StepContext context;
    context.forces = list;
    context.computeForces(cloth);
    return cloth.force;
}

bool near(const Vec3& a, const Vec3& b, Real tolerance = 1e-5f) {
    return (a - b).norm() < tolerance;
}

QByteArray text(const Vec3& v) {
    return QString("(%1, %2, %3)").arg(v.x()).arg(v.y()).arg(v.z()).toUtf8();
}

// centre (1, 2, 3), axis (0, 2, 0): the length of the axis must not matter.
void setUp(Force& vortex, double strength, const char* profile) {
    vortex.params().set("center", Vec3d(1, 2, 3));
    vortex.params().set("axis", Vec3d(0, 2, 0));
    vortex.params().set("strength", strength);
    vortex.params().set("radius", 0.5);
    vortex.params().set("profile", std::string(profile));
}

const Vec3 kCenter(1, 2, 3);

}  // namespace

class TestVortex : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        const std::string origin = tutorial::test::registry().originOf("vortex");
        QVERIFY2(origin.ends_with("weft_tutorial.so"), origin.c_str());
        auto vortex = createVortex();
        const ParameterSet& params = vortex->params();
        QCOMPARE(params.names(), (std::vector<std::string>{"center", "axis", "strength", "radius",
                                                           "profile", "falloff", "sink"}));
        for (const Parameter& p : params.all()) {
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
            QVERIFY2(!p.spec.group.empty(), p.spec.name.c_str());
        }
        QCOMPARE(params.find("center")->spec.type, ParamType::Vec3);
        QCOMPARE(params.getVec3("axis"), Vec3d(0, 1, 0));
        const ParamSpec& strength = params.find("strength")->spec;
        QCOMPARE(strength.type, ParamType::Real);
        QCOMPARE(strength.unit, std::string("N"));
        QCOMPARE(*strength.min, -10.0);
        QCOMPARE(*strength.max, 10.0);
        QCOMPARE(params.getReal("strength"), 0.005);
        QCOMPARE(params.find("radius")->spec.unit, std::string("m"));
        QCOMPARE(params.find("falloff")->spec.unit, std::string("m"));
        const ParamSpec& profile = params.find("profile")->spec;
        QCOMPARE(profile.type, ParamType::Enum);
        QCOMPARE(profile.choices, (std::vector<std::string>{"rankine", "solid", "constant"}));
        QCOMPARE(params.getString("profile"), std::string("rankine"));
        QCOMPARE(params.find("sink")->spec.type, ParamType::Bool);
        QCOMPARE(params.getBool("sink"), false);
        QVERIFY(vortex->findAction("reverse"));
    }

    // Rankine, strength 2 N, R = 0.5 m, axis +y through (1, 2, 3). With q the offset from the
    // axis, the direction is a × q / |q|:
    //  - q = (0.25, 0, 0), inside the core: size 2 × 0.25 / 0.5 = 1 N, (0, 1, 0) × (1, 0, 0)
    //    = (0, 0, -1), so F = (0, 0, -1) N;
    //  - 5 m up the axis, q = (0, 0, 1), outside: size 2 × 0.5 / 1 = 1 N, (0, 1, 0) ×
    //    (0, 0, 1) = (1, 0, 0), so F = (1, 0, 0) N (no falloff: the height does not matter);
    //  - q = (-0.3, 0, 0.4), |q| = R: size 2 N along (0, 1, 0) × (-0.6, 0, 0.8) = (0.8, 0,
    //    0.6), so F = (1.6, 0, 1.2) N;
    //  - on the axis: no direction, no force; pinned: none either.
    void rankineByHand() {
        auto vortex = createVortex();
        setUp(*vortex, 2.0, "rankine");
        const auto f = forcesAt(*vortex,
                                {kCenter + Vec3(0.25f, 0, 0), kCenter + Vec3(0, 5, 1),
                                 kCenter + Vec3(-0.3f, -1, 0.4f), kCenter + Vec3(0, 3, 0)},
                                {kCenter + Vec3(0.25f, 0, 0)});
        QVERIFY2(near(f[0], Vec3(0, 0, -1)), text(f[0]));
        QVERIFY2(near(f[1], Vec3(1, 0, 0)), text(f[1]));
        QVERIFY2(near(f[2], Vec3(1.6f, 0, 1.2f)), text(f[2]));
        QCOMPARE(f[3], Vec3(Vec3::Zero()));
        QCOMPARE(f[4], Vec3(Vec3::Zero()));
    }

    // At rho = 1 m = 2 R with strength 2 N: rankine 2 × 0.5 / 1 = 1 N, solid 2 × 1 / 0.5 = 4 N,
    // constant 2 N, all along (1, 0, 0). At rho = R the Rankine profile is continuous: 2 N
    // from both sides (to 0.1 %).
    void profilesByHand_data() {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<float>("size");
        QTest::newRow("rankine") << "rankine" << 1.0f;
        QTest::newRow("solid") << "solid" << 4.0f;
        QTest::newRow("constant") << "constant" << 2.0f;
    }
    void profilesByHand() {
        QFETCH(QString, profile);
        QFETCH(float, size);
        auto vortex = createVortex();
        setUp(*vortex, 2.0, profile.toUtf8().constData());
        const auto f = forcesAt(*vortex, {kCenter + Vec3(0, 0, 1)});
        QVERIFY2(near(f[0], Vec3(size, 0, 0)), text(f[0]));
    }
    void rankineIsContinuousAtTheCore() {
        auto vortex = createVortex();
        setUp(*vortex, 2.0, "rankine");
        const auto f =
            forcesAt(*vortex, {kCenter + Vec3(0, 0, 0.4995f), kCenter + Vec3(0, 0, 0.5005f)});
        QVERIFY2(std::abs(f[0].norm() - 2) < 2e-3f, text(f[0]));
        QVERIFY2(std::abs(f[1].norm() - 2) < 2e-3f, text(f[1]));
    }

    // falloff 2 m: 2 m above or below the centre the force is e^-1 = 0.367879 of what it is
    // at the centre's height: (0.367879, 0, 0) N at rho = 1 m (rankine, 2 N, R = 0.5 m). The
    // axis turned to -y turns the air the other way: (-0.367879, 0, 0).
    void fadesAlongTheAxis() {
        auto vortex = createVortex();
        setUp(*vortex, 2.0, "rankine");
        vortex->params().set("falloff", 2.0);
        auto f = forcesAt(*vortex, {kCenter + Vec3(0, 2, 1), kCenter + Vec3(0, -2, 1),
                                    kCenter + Vec3(0, 0, 1)});
        QVERIFY2(near(f[0], Vec3(0.367879f, 0, 0)), text(f[0]));
        QVERIFY2(near(f[1], Vec3(0.367879f, 0, 0)), text(f[1]));
        QVERIFY2(near(f[2], Vec3(1, 0, 0)), text(f[2]));
        vortex->params().set("axis", Vec3d(0, -1, 0));
        f = forcesAt(*vortex, {kCenter + Vec3(0, 2, 1)});
        QVERIFY2(near(f[0], Vec3(-0.367879f, 0, 0)), text(f[0]));
    }

    // sink: at q = (0, 0, 1) the 1 N swirl (1, 0, 0) gets the pull -1 N q / |q| = (0, 0, -1).
    void sinkPullsTowardsTheAxis() {
        auto vortex = createVortex();
        setUp(*vortex, 2.0, "rankine");
        vortex->params().set("sink", true);
        const auto f = forcesAt(*vortex, {kCenter + Vec3(0, 0, 1), kCenter + Vec3(0.25f, 0, 0)});
        QVERIFY2(near(f[0], Vec3(1, 0, -1)), text(f[0]));
        QVERIFY2(near(f[1], Vec3(-1, 0, -1)), text(f[1]));  // (0, 0, -1) and the pull (-1, 0, 0)
    }

    // reverse negates the strength through the parameter set (checked, and seen by panels),
    // which negates every force; twice gives the original back exactly.
    void reverseTurnsTheOtherWay() {
        auto vortex = createVortex();
        setUp(*vortex, 2.0, "rankine");
        const std::vector<Vec3> points = {kCenter + Vec3(0.25f, 0, 0),
                                          kCenter + Vec3(-0.3f, 1, 0.4f)};
        const auto before = forcesAt(*vortex, points);
        Cloth cloth;
        ActionContext context{cloth, 0.0};
        const auto revision = vortex->params().revision();
        vortex->invoke("reverse", context);
        QCOMPARE(vortex->params().getReal("strength"), -2.0);
        QVERIFY(vortex->params().revision() > revision);
        const auto reversed = forcesAt(*vortex, points);
        for (std::size_t k = 0; k < points.size(); ++k) QCOMPARE(reversed[k], Vec3(-before[k]));
        vortex->invoke("reverse", context);
        QCOMPARE(forcesAt(*vortex, points), before);
    }

    void badValuesAreRefusedNamingTheParameter() {
        auto vortex = createVortex();
        auto refused = [&](const char* name, const ParamValue& value) {
            try {
                vortex->params().set(name, value);
            } catch (const ParameterError& e) {
                return QString(e.what()).startsWith(QString("vortex.") + name);
            }
            return false;
        };
        QVERIFY(refused("strength", 10.5));
        QVERIFY(refused("radius", 0.0));
        QVERIFY(refused("falloff", -1.0));
        QVERIFY(refused("profile", std::string("tornado")));
        QVERIFY(refused("center", Vec3d(0, std::nan(""), 0)));
        vortex->params().set("axis", Vec3d(0, 0, 0));
        Cloth cloth;
        cloth.addParticle(Vec3::Zero(), 1);
        try {
            vortex->attach(cloth);
            QFAIL("a zero axis was accepted");
        } catch (const ParameterError& e) {
            QVERIFY2(QString(e.what()).startsWith("vortex.axis"), e.what());
        }
    }

    // 2000 points spread over a 6 m cube about an oblique axis: the force never has a part
    // along the axis, none towards it without the sink, and its size is the profile formula
    // evaluated here in double precision from the distance to the axis alone.
    void swirlInvariants() {
        auto vortex = createVortex();
        const Vec3d center(0.5, -1, 2), axis = Vec3d(1, 2, -2) / 3;
        vortex->params().set("center", center);
        vortex->params().set("axis", Vec3d(3 * axis));
        vortex->params().set("strength", -1.5);
        vortex->params().set("radius", 0.8);
        vortex->params().set("falloff", 4.0);
        std::vector<Vec3> points;
        std::uint32_t seed = 12345;
        auto uniform = [&seed] {  // a linear congruential generator: the same points every run
            seed = seed * 1664525u + 1013904223u;
            return double(seed >> 8) / double(1u << 24) * 6 - 3;
        };
        for (int k = 0; k < 2000; ++k)
            points.emplace_back(Vec3d(uniform(), uniform(), uniform()).cast<Real>() +
                                center.cast<Real>());
        const auto f = forcesAt(*vortex, points);
        double worst = 0;
        for (std::size_t k = 0; k < points.size(); ++k) {
            const Vec3d r = points[k].cast<double>() - center;
            const double z = r.dot(axis);
            const Vec3d q = r - z * axis;
            const double rho = q.norm();
            const double profile = rho <= 0.8 ? rho / 0.8 : 0.8 / rho;
            const double size = 1.5 * profile * std::exp(-std::abs(z) / 4.0);
            const Vec3d force = f[k].cast<double>();
            QVERIFY(std::abs(force.dot(axis)) < 1e-6);
            QVERIFY(std::abs(force.dot(q / rho)) < 1e-6);
            worst = std::max(worst, std::abs(force.norm() - size));
            // strength -1.5: clockwise about the axis, so (q × F)·axis < 0.
            QVERIFY(q.cross(force).dot(axis) < 0);
        }
        qInfo("largest difference from the formula: %.3g N", worst);
        QVERIFY(worst < 1e-5);
    }
};

QTEST_GUILESS_MAIN(TestVortex)
#include "test_vortex.moc"
