// The sphere plugin: the report's rule, `stop` (inside: velocity and force 0, moved onto the
// surface along the centre-to-particle direction) and the contact response (onto the
// surface, restitution, Coulomb friction along the outward normal), on hand-placed particles
// with figures worked by hand, on a cloth falling onto the sphere after every step, and against
// the incline law at a point of the sphere whose tangent plane slopes by 30°.

#include "CreateComponent.h"
#include "RecordingCollider.h"
#include "RenderMeshChecks.h"
#include "TestSupport.h"

#include <weft/Collider.h>
#include <weft/Drawable.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>
#include <weft/Roles.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cmath>
#include <memory>
#include <numbers>

using namespace weft;
using test::create;

namespace {

constexpr double kG = 9.81;
const Vec3 kCenter(0, -3, 0);

void resolveOnce(Collider& collider, Cloth& cloth, Real dt) {
    StepContext context;
    context.dt = dt;
    collider.resolve(context, cloth);
}

std::shared_ptr<Integrator> eulerWithoutViscosity(const Registry& registry, double dt) {
    auto integrator = create<Integrator>(registry, "semi_implicit_euler");
    integrator->params().set("dt", dt);
    integrator->params().set("viscosity", 1.0);
    return integrator;
}

}  // namespace

class TestSphere : public QObject {
    Q_OBJECT
    std::unique_ptr<Registry> registry_;

private slots:
    void initTestCase() {
        registry_ = test::standardRegistry();
        const std::string origin = registry_->originOf("sphere");
        QVERIFY2(origin.ends_with("weft_sphere.so"), origin.c_str());
        for (const char* needed : {"semi_implicit_euler", "gravity", "springs"})
            QVERIFY2(registry_->find(needed), needed);
    }

    void defaultsAndShape() {
        auto sphere = create<Collider>(*registry_, "sphere");
        QCOMPARE(sphere->params().getVec3("center"), Vec3d(0, -3, 0));
        QCOMPARE(sphere->params().getReal("radius"), 1.0);
        QCOMPARE(sphere->params().getString("response"), std::string("contact"));
        QCOMPARE(sphere->params().getReal("thickness"), 0.005);
        for (const Parameter& p : sphere->params().all()) {
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
            QVERIFY2(!p.spec.group.empty(), p.spec.name.c_str());
        }
        // Drawn as itself: every vertex on the surface, normals outward, and the area of the
        // tessellation within 1 % of 4 pi r^2.
        const Drawable* drawable = roleOf<Drawable>(*sphere);
        QVERIFY(drawable);
        const RenderMesh mesh = drawable->renderMesh();
        QCOMPARE(mesh.surface, RenderMesh::Surface::Solid);
        QVERIFY(test::drawsSurfaceOf(mesh, *sphere, 1e-5f));
        QVERIFY(std::abs(test::renderMeshArea(mesh) / (4 * std::numbers::pi) - 1) < 0.01);
        const auto revision = drawable->renderRevision();
        sphere->params().set("radius", 2.0);
        QVERIFY(drawable->renderRevision() != revision);
        QVERIFY(test::drawsSurfaceOf(drawable->renderMesh(), *sphere, 1e-5f));
        sphere->params().set("radius", 1.0);
        // |p - c| - r: 2 m above the centre is 1 m outside; the centre is 1 m inside.
        QCOMPARE(sphere->signedDistance(kCenter + Vec3(0, 2, 0)), Real(1));
        QCOMPARE(sphere->signedDistance(kCenter), Real(-1));
    }

    void zeroRadiusIsRefused() {
        auto sphere = create<Collider>(*registry_, "sphere");
        sphere->params().set("radius", 0.0);
        Cloth cloth;
        cloth.addParticle(Vec3::Zero(), 1);
        try {
            sphere->attach(cloth);
            QFAIL("a radius of 0 was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).startsWith("sphere.radius"), error.what());
        }
        QVERIFY_EXCEPTION_THROWN(sphere->params().set("radius", -1.0), ParameterError);
    }

    // The report's rule: a particle at c + (0.3, 0.4, 0) (0.5 m from the centre) goes to
    // c + (0.6, 0.8, 0), exactly on the surface, with velocity and force 0; one at the very
    // centre goes straight up to c + (0, 1, 0); outside or pinned: untouched.
    void stopRulePutsParticlesOnTheSurface() {
        auto sphere = create<Collider>(*registry_, "sphere");
        sphere->params().set("response", std::string("stop"));
        Cloth cloth;
        cloth.addParticle(kCenter + Vec3(0.3f, 0.4f, 0), 1);
        cloth.addParticle(kCenter, 1);
        cloth.addParticle(kCenter + Vec3(0, 1.5f, 0), 1);
        cloth.addParticle(kCenter + Vec3(0, 0.5f, 0), 1);
        cloth.pin(3);
        for (std::size_t p = 0; p < 4; ++p) {
            cloth.v[p] = Vec3(1, -2, 3);
            cloth.force[p] = Vec3(4, 5, 6);
        }
        const Cloth before = cloth;
        sphere->attach(cloth);
        resolveOnce(*sphere, cloth, 0.01f);
        QVERIFY((cloth.x[0] - (kCenter + Vec3(0.6f, 0.8f, 0))).norm() < 1e-6f);
        QVERIFY(std::abs((cloth.x[0] - kCenter).norm() - 1) < 1e-6f);
        QVERIFY((cloth.x[1] - (kCenter + Vec3(0, 1, 0))).norm() < 1e-6f);
        for (int p : {0, 1}) {
            QCOMPARE(cloth.v[p], Vec3(Vec3::Zero()));
            QCOMPARE(cloth.force[p], Vec3(Vec3::Zero()));
        }
        for (int p : {2, 3}) {
            QCOMPARE(cloth.x[p], before.x[p]);
            QCOMPARE(cloth.v[p], before.v[p]);
            QCOMPARE(cloth.force[p], before.force[p]);
        }
    }

    // Contact, e = 0.5, mu = 0.3, dt = 0.01 s, at the top of the sphere (outward normal +y):
    // a particle 0.1 m inside with v = (3, -2, 0) goes to the default thickness, 5 mm
    // outside the surface; vn = -2 becomes +1,
    // friction takes mu |dvn| = 0.9 of vt = 3 leaving 2.1, and the step's displacement
    // loses dt 0.9 = 9 mm along x. With thickness 0.1 a particle 1.05 m from the centre
    // goes to 1.1 m.
    void contactRuleFiguresByHand() {
        auto sphere = create<Collider>(*registry_, "sphere");
        sphere->params().set("response", std::string("contact"));
        sphere->params().set("restitution", 0.5);
        Cloth cloth;
        cloth.addParticle(kCenter + Vec3(0, 0.9f, 0), 1);
        cloth.v[0] = Vec3(3, -2, 0);
        sphere->attach(cloth);
        resolveOnce(*sphere, cloth, 0.01f);
        QVERIFY((cloth.x[0] - (kCenter + Vec3(-0.009f, 1.005f, 0))).norm() < 1e-6f);
        QVERIFY((cloth.v[0] - Vec3(2.1f, 1, 0)).norm() < 1e-5f);

        sphere->params().set("thickness", 0.1);
        const Vec3 direction = Vec3(1, 1, 0).normalized();
        cloth.x[0] = kCenter + 1.05f * direction;
        cloth.v[0] = Vec3::Zero();
        resolveOnce(*sphere, cloth, 0.01f);
        QVERIFY((cloth.x[0] - (kCenter + 1.1f * direction)).norm() < 1e-6f);
        QCOMPARE(cloth.v[0], Vec3(Vec3::Zero()));
    }

    // A flat 9 x 9 cloth, 2 m square, centred 0.5 m above the top of the sphere, falls onto
    // it and drapes (dt = 0.5 ms, 1.5 s). The stop rule puts every particle that entered the
    // sphere back on its surface, contact every particle closer than the thickness (5 mm) at
    // that distance, so after every step no particle is nearer than that by more than
    // 10 µm (float resolution at |x| = 3 is 0.24 µm). The stop rule also leaves each of
    // them at rest with zero force, exactly on the surface.
    void fallingClothStaysOutside_data() {
        QTest::addColumn<QString>("response");
        QTest::newRow("stop") << "stop";
        QTest::newRow("contact") << "contact";
    }
    void fallingClothStaysOutside() {
        QFETCH(QString, response);
        Scene scene;
        GridSpec grid;
        grid.rows = 9;
        grid.cols = 9;
        grid.width = 2;
        grid.height = 2;
        grid.plane = GridSpec::Plane::XZ;
        grid.origin = Vec3d(-1, -1.5, -1);
        scene.cloth.grid = grid;
        scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
        scene.cloth.mass.value = 0.01;
        scene.integrator = eulerWithoutViscosity(*registry_, 5e-4);
        scene.forces.push_back(create<Force>(*registry_, "gravity"));
        scene.forces.push_back(create<Force>(*registry_, "springs"));
        auto recorder = std::make_shared<test::RecordingCollider>();
        auto sphere = create<Collider>(*registry_, "sphere");
        sphere->params().set("response", response.toStdString());
        scene.colliders = {recorder, sphere};
        Simulation sim(scene);
        const bool stop = response == "stop";
        const Real reach = stop ? Real(1) : Real(1.005);

        std::vector<char> touched(sim.cloth().particleCount(), 0);
        double deepest = 0;
        for (int s = 0; s < 3000; ++s) {
            sim.step();
            const Cloth& cloth = sim.cloth();
            for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
                const Real after = sphere->signedDistance(cloth.x[p]);
                deepest = std::max(deepest, double(-after));
                QVERIFY2(after >= reach - 1 - 1e-5f,
                         qPrintable(QString("step %1 particle %2: %3 m").arg(s).arg(p).arg(after)));
                const bool inside = (recorder->x[p] - kCenter).norm() < reach;
                if (!inside) continue;
                touched[p] = 1;
                if (stop) {
                    QCOMPARE(cloth.v[p], Vec3(Vec3::Zero()));
                    QCOMPARE(cloth.force[p], Vec3(Vec3::Zero()));
                    QVERIFY(std::abs(after) < 1e-5f);
                }
            }
        }
        int count = 0;
        for (char t : touched) count += t;
        qInfo("%s: %d particles touched, deepest %.3g m inside", qPrintable(response), count,
              deepest);
        QVERIFY2(count >= 9, qPrintable(QString::number(count)));  // the cloth did drape
    }

    // A particle at rest on the sphere 30° from the top, where the tangent plane slopes by
    // 30°: contact, gravity 9.81, dt = 1 ms. mu = 0.3: it starts sliding with
    //     a = g (sin 30° - 0.3 cos 30°) = 2.3563 m/s²
    // (over the first 20 ms it turns by a t² / 2r = 0.5 mrad, changing a by 0.2 %), staying
    // on the surface. mu = 0.6 > tan 30°: it sticks for a whole second.
    void frictionOnTheSphereFollowsTheInclineLaw() {
        const double a = kG * (0.5 - 0.3 * std::sqrt(3.0) / 2);
        Cloth end;
        QVERIFY(runOnSphere(0.3, 20, end));
        // Unit tangent pointing down the slope at 30° from the top, in the xy plane.
        const Vec3 downSlope(Real(std::sqrt(3.0) / 2), -0.5f, 0);
        const double speed = double(end.v[0].norm());
        const double measured = speed / 0.020;
        qInfo("mu 0.3: acceleration along the surface %.5f m/s^2 (expected %.5f)", measured, a);
        QVERIFY(std::abs(measured - a) < 0.01 * a);
        QVERIFY(end.v[0].normalized().dot(downSlope) > 0.9999f);

        QVERIFY(runOnSphere(0.6, 1000, end));
        const double moved = double((end.x[0] - start()).norm());
        qInfo("mu 0.6: moved %.3g m in 1 s", moved);
        QVERIFY2(moved < 1e-5, qPrintable(QString::number(moved)));
    }

private:
    // At the default thickness, 5 mm, from the surface.
    static Vec3 start() { return kCenter + 1.005f * Vec3(0.5f, Real(std::sqrt(3.0) / 2), 0); }

    // A 2 x 2 grid without springs whose vertex 0 starts on the sphere at start(); the
    // other three, 1 m away along x or z, miss the sphere. Checks that vertex 0 stays on the
    // surface after every step.
    bool runOnSphere(double mu, int steps, Cloth& end) {
        Scene scene;
        GridSpec grid;
        grid.rows = 2;
        grid.cols = 2;
        grid.width = 1;
        grid.height = 1;
        grid.plane = GridSpec::Plane::XZ;
        grid.origin = start().cast<double>();
        scene.cloth.grid = grid;
        scene.cloth.structural.enabled = false;
        scene.cloth.shear.enabled = false;
        scene.cloth.bend.enabled = false;
        scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
        scene.cloth.mass.value = 1;
        scene.integrator = eulerWithoutViscosity(*registry_, 1e-3);
        scene.forces.push_back(create<Force>(*registry_, "gravity"));
        auto sphere = create<Collider>(*registry_, "sphere");
        sphere->params().set("response", std::string("contact"));
        sphere->params().set("mu", mu);
        scene.colliders.push_back(sphere);
        Simulation sim(scene);
        for (int s = 0; s < steps; ++s) {
            sim.step();
            const Real d = sphere->signedDistance(sim.cloth().x[0]) - Real(0.005);
            if (std::abs(d) > 1e-5f) {
                qWarning("step %d: particle 0 is %g m off the surface", s, double(d));
                return false;
            }
        }
        end = sim.cloth();
        return true;
    }
};

QTEST_GUILESS_MAIN(TestSphere)
#include "test_sphere.moc"
