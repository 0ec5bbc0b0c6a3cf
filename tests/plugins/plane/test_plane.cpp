// The plane plugin: the report's ground rule, `stop` (on or below the plane: velocity 0,
// position kept) and the contact response (back to the surface, restitution, Coulomb
// friction), checked on hand-placed particles against figures worked by hand, on falling
// cloths after every step, and against the analytic incline: a particle on a 30° slope slides
// with a = g (sin 30° - mu cos 30°) when tan 30° > mu and sticks otherwise.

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
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cmath>
#include <memory>
#include <numbers>

using namespace weft;
using test::create;

namespace {

constexpr double kG = 9.81;

void resolveOnce(Collider& collider, Cloth& cloth, Real dt) {
    StepContext context;
    context.dt = dt;
    collider.resolve(context, cloth);
}

Scene fallingScene(const Registry& registry, const GridSpec& grid, double dt) {
    Scene scene;
    scene.cloth.grid = grid;
    scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
    scene.cloth.mass.value = 0.01;
    scene.integrator = create<Integrator>(registry, "semi_implicit_euler");
    scene.integrator->params().set("dt", dt);
    scene.integrator->params().set("viscosity", 1.0);
    scene.forces.push_back(create<Force>(registry, "gravity"));
    scene.forces.push_back(create<Force>(registry, "springs"));
    return scene;
}

// The unit normal of a plane tilted by 30° about z: the slope falls towards +x.
const Vec3d kInclineNormal(0.5, std::sqrt(3.0) / 2, 0);
const Vec3 kDownSlope(Real(std::sqrt(3.0) / 2), Real(-0.5), 0);

}  // namespace

class TestPlane : public QObject {
    Q_OBJECT
    std::unique_ptr<Registry> registry_;

private slots:
    void initTestCase() {
        registry_ = test::standardRegistry();
        const std::string origin = registry_->originOf("plane");
        QVERIFY2(origin.ends_with("weft_plane.so"), origin.c_str());
        for (const char* needed : {"semi_implicit_euler", "gravity", "springs"})
            QVERIFY2(registry_->find(needed), needed);
    }

    // The report's ground, y = -10, with a contact 5 mm thick by default (the report's rule
    // is `response: stop`), at rest.
    void defaultsAreTheReportsGroundWithContact() {
        auto plane = create<Collider>(*registry_, "plane");
        QCOMPARE(plane->params().getVec3("point"), Vec3d(0, -10, 0));
        QCOMPARE(plane->params().getVec3("normal"), Vec3d(0, 1, 0));
        QCOMPARE(plane->params().getString("response"), std::string("contact"));
        QCOMPARE(plane->params().getReal("mu"), 0.3);
        QCOMPARE(plane->params().getReal("restitution"), 0.0);
        QCOMPARE(plane->params().getReal("thickness"), 0.005);
        QCOMPARE(plane->params().getVec3("velocity"), Vec3d(0, 0, 0));
        QCOMPARE(plane->params().getVec3("angular_velocity"), Vec3d(0, 0, 0));
        for (const Parameter& p : plane->params().all()) {
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
            QVERIFY2(!p.spec.group.empty(), p.spec.name.c_str());
        }
    }

    // A scene written with `response: seed`, the old name of `stop`, loads as `stop` with a
    // note naming the parameter, and saves the current name: read back, it has no note.
    void theOldResponseNameLoadsAndSavesAsStop() {
        const std::string text = "weft: 1\ncloth: {grid: {}}\n"
                                 "integrator: {type: semi_implicit_euler}\n"
                                 "colliders:\n  - {type: plane, name: ground, response: seed}\n";
        const Scene scene = parseScene(text, "old.yaml", *registry_);
        QCOMPARE(scene.colliders.size(), std::size_t(1));
        const ParameterSet& params = scene.colliders[0]->params();
        QCOMPARE(params.getString("response"), std::string("stop"));
        QCOMPARE(params.notes().size(), std::size_t(1));
        QVERIFY2(
            params.notes()[0].text.starts_with("ground.response: 'seed' is the old name of 'stop'"),
            params.notes()[0].text.c_str());
        const std::string saved = sceneToYaml(scene);
        QVERIFY2(saved.find("response: stop") != std::string::npos, saved.c_str());
        QVERIFY2(saved.find("seed") == std::string::npos, saved.c_str());
        const Scene again = parseScene(saved, "saved.yaml", *registry_);
        QCOMPARE(again.colliders.size(), std::size_t(1));
        QCOMPARE(again.colliders[0]->params().getString("response"), std::string("stop"));
        QVERIFY(again.colliders[0]->params().notes().empty());
    }

    // normal (0, 2, 0) through (0, -10, 0): the distance of (3, -7, 1) is 3. normal (1, 1, 0)
    // through the origin: the distance of (1, 0, 0) is 1/sqrt 2.
    void signedDistanceUsesTheNormalisedNormal() {
        auto plane = create<Collider>(*registry_, "plane");
        plane->params().set("normal", Vec3d(0, 2, 0));
        QCOMPARE(plane->signedDistance(Vec3(3, -7, 1)), Real(3));
        // Drawn as ground through its point: every vertex on the plane, normals along (0, 1, 0).
        const Drawable* drawable = roleOf<Drawable>(*plane);
        QVERIFY(drawable);
        const RenderMesh mesh = drawable->renderMesh();
        QCOMPARE(mesh.surface, RenderMesh::Surface::Ground);
        QVERIFY(test::drawsSurfaceOf(mesh, *plane, 1e-3f));
        Vec3 centre = Vec3::Zero();
        for (const Vec3& p : mesh.positions) centre += p / Real(mesh.positions.size());
        QVERIFY((centre - Vec3(0, -10, 0)).norm() < 1e-3f);
        for (const Vec3& n : mesh.normals) QVERIFY((n - Vec3(0, 1, 0)).norm() < 1e-6f);
        plane->params().set("point", Vec3d(0, 0, 0));
        plane->params().set("normal", Vec3d(1, 1, 0));
        QVERIFY(std::abs(plane->signedDistance(Vec3(1, 0, 0)) - Real(1 / std::sqrt(2.0))) < 1e-6f);
    }

    void zeroNormalIsRefused() {
        auto plane = create<Collider>(*registry_, "plane");
        plane->params().set("normal", Vec3d(0, 0, 0));
        Cloth cloth;
        cloth.addParticle(Vec3::Zero(), 1);
        try {
            plane->attach(cloth);
            QFAIL("a zero normal was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).startsWith("plane.normal"), error.what());
        }
    }

    // The report's rule: y <= -10 gets velocity 0 and keeps its position; above, nothing
    // changes; a pinned particle is never touched.
    void stopRuleStopsWithoutMoving() {
        auto plane = create<Collider>(*registry_, "plane");
        plane->params().set("response", std::string("stop"));
        Cloth cloth;
        cloth.addParticle(Vec3(0, -10, 0), 1);     // exactly on the plane
        cloth.addParticle(Vec3(1, -10.5f, 0), 1);  // below
        cloth.addParticle(Vec3(0, -9.9f, 0), 1);   // above
        cloth.addParticle(Vec3(2, -11, 0), 1);     // below, pinned
        cloth.pin(3);
        for (Vec3& v : cloth.v) v = Vec3(1, -2, 3);
        const Cloth before = cloth;
        plane->attach(cloth);
        resolveOnce(*plane, cloth, 0.01f);
        QCOMPARE(cloth.v[0], Vec3(Vec3::Zero()));
        QCOMPARE(cloth.v[1], Vec3(Vec3::Zero()));
        QCOMPARE(cloth.v[2], before.v[2]);
        QCOMPARE(cloth.v[3], before.v[3]);
        for (int p = 0; p < 4; ++p) QCOMPARE(cloth.x[p], before.x[p]);
    }

    // Contact, e = 0.5, mu = 0.3, dt = 0.01 s, thickness 5 mm. A particle 1 cm below y = -10
    // with v = (3, -2, 0): back to y = -9.995; vn = -2 becomes +1 (|dvn| = 3); friction takes
    // mu |dvn| = 0.9 from vt = 3, leaving 2.1, and the step's displacement loses
    // dt 0.9 = 9 mm along x. With mu = 10 friction could take 30 but stops at vt = 0 (x
    // loses dt 3 = 3 cm). Moving away (vn > 0): only put back. Thickness 0.05: a particle at
    // 2 cm goes to 5 cm.
    void contactRuleFiguresByHand() {
        auto plane = create<Collider>(*registry_, "plane");
        plane->params().set("response", std::string("contact"));
        plane->params().set("restitution", 0.5);
        Cloth cloth;
        cloth.addParticle(Vec3(0, -10.01f, 0), 1);
        cloth.addParticle(Vec3(0, -10.01f, 0), 1);
        cloth.addParticle(Vec3(0, -12, 0), 1);
        cloth.pin(2);
        cloth.v[0] = Vec3(3, -2, 0);
        cloth.v[1] = Vec3(1, 2, 0);
        cloth.v[2] = Vec3(3, -2, 0);
        plane->attach(cloth);
        resolveOnce(*plane, cloth, 0.01f);
        QVERIFY((cloth.x[0] - Vec3(-0.009f, -9.995f, 0)).norm() < 2e-6f);
        QVERIFY((cloth.v[0] - Vec3(2.1f, 1, 0)).norm() < 1e-5f);
        QVERIFY((cloth.x[1] - Vec3(0, -9.995f, 0)).norm() < 2e-6f);
        QCOMPARE(cloth.v[1], Vec3(1, 2, 0));
        QCOMPARE(cloth.x[2], Vec3(0, -12, 0));  // pinned: untouched
        QCOMPARE(cloth.v[2], Vec3(3, -2, 0));

        plane->params().set("mu", 10.0);
        cloth.x[0] = Vec3(0, -10.01f, 0);
        cloth.v[0] = Vec3(3, -2, 0);
        resolveOnce(*plane, cloth, 0.01f);
        QVERIFY((cloth.x[0] - Vec3(-0.03f, -9.995f, 0)).norm() < 2e-6f);
        QVERIFY((cloth.v[0] - Vec3(0, 1, 0)).norm() < 1e-5f);

        plane->params().set("thickness", 0.05);
        cloth.x[1] = Vec3(0, -9.98f, 0);
        cloth.v[1] = Vec3(0, -1, 0);
        resolveOnce(*plane, cloth, 0.01f);
        QVERIFY(std::abs(cloth.x[1].y() - Real(-9.95)) < 2e-6f);
        QVERIFY((cloth.v[1] - Vec3(0, 0.5f, 0)).norm() < 1e-6f);  // bounced: e 1 m/s
    }

    // A flat 6 x 6 cloth, 1 m square, 0.5 m above the report's ground tilted by 20° about z
    // (normal (sin 20°, cos 20°, 0) through (0, -10, 0)): its +x edge lands first, then the
    // rest, and it slides off down the slope (dt = 0.5 ms, 1.5 s). After every step:
    //  - contact: no particle is below the surface (plane + thickness) by more than 10 µm
    //    (float resolution at |y| = 10 is 1 µm);
    //  - stop: a particle that the integrator left at or below the plane has velocity 0
    //    and the position the integrator gave it, one that it left above is untouched.
    //    Since the rule never moves a particle, the bound is one step's travel: a particle
    //    ends at most dt |v| deeper than it was before the step, v being the velocity it
    //    was moved with (dt |a| for a particle already stopped, so resting contact sinks
    //    by dt² |a| per step).
    void fallingClothStaysOnTheGround_data() {
        QTest::addColumn<QString>("response");
        QTest::addColumn<double>("thickness");
        QTest::newRow("stop") << "stop" << 0.005;  // the report's rule uses no thickness
        QTest::newRow("contact") << "contact" << 0.005;
        QTest::newRow("contact, 2 cm thick") << "contact" << 0.02;
    }
    void fallingClothStaysOnTheGround() {
        QFETCH(QString, response);
        QFETCH(double, thickness);
        GridSpec grid;
        grid.rows = 6;
        grid.cols = 6;
        grid.width = 1;
        grid.height = 1;
        grid.plane = GridSpec::Plane::XZ;
        grid.origin = Vec3d(-0.5, -9.5, -0.5);
        const double dt = 5e-4;
        Scene scene = fallingScene(*registry_, grid, dt);
        auto recorder = std::make_shared<test::RecordingCollider>();
        auto plane = create<Collider>(*registry_, "plane");
        plane->params().set("response", response.toStdString());
        plane->params().set("thickness", thickness);
        const double tilt = 20 * std::numbers::pi / 180;
        plane->params().set("normal", Vec3d(std::sin(tilt), std::cos(tilt), 0));
        scene.colliders = {recorder, plane};
        Simulation sim(scene);
        const bool stop = response == "stop";
        const Real h = stop ? Real(0) : Real(thickness);

        std::vector<Real> depth(sim.cloth().particleCount(), 0);
        std::vector<char> touched(sim.cloth().particleCount(), 0);
        double deepest = 0;
        for (int s = 0; s < 3000; ++s) {
            sim.step();
            const Cloth& cloth = sim.cloth();
            for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
                const Real before = plane->signedDistance(recorder->x[p]);
                const Real after = plane->signedDistance(cloth.x[p]);
                if (before <= h) touched[p] = 1;
                deepest = std::max(deepest, double(-after));
                if (!stop) {
                    QVERIFY2(
                        after >= h - 1e-5f,
                        qPrintable(QString("step %1 particle %2: %3 m").arg(s).arg(p).arg(after)));
                    continue;
                }
                if (before <= h) {
                    QCOMPARE(cloth.v[p], Vec3(Vec3::Zero()));
                } else {
                    QCOMPARE(cloth.v[p], recorder->v[p]);
                }
                QCOMPARE(cloth.x[p], recorder->x[p]);
                const Real newDepth = std::max(Real(0), -after);
                const Real travel = Real(dt) * recorder->v[p].norm();
                QVERIFY2(newDepth <= depth[p] + travel + 1e-6f,
                         qPrintable(QString("step %1 particle %2").arg(s).arg(p)));
                depth[p] = newDepth;
            }
        }
        int count = 0;
        for (char t : touched) count += t;
        QVERIFY2(count == 36, qPrintable(QString::number(count)));  // the cloth did land
        qInfo("%s: %d particles touched, deepest %.3g m below the plane", qPrintable(response),
              count, deepest);
    }

    // A flat 3 x 3 cloth (xz plane) 0.5 m above the ground falls as one body (its springs
    // stay at rest), so the discrete free fall is exact: after step n, v = n dt g and the
    // drop is dt² g n (n + 1) / 2. At dt = 1 ms it first reaches the ground at the
    // smallest n with dt² g n (n + 1) / 2 >= 0.5, at most one step's travel dt v deep; from
    // then the stop rule sinks it by dt² g = 9.81 µm per step, each step's sum rounded
    // to the float spacing at |y| = 10 (2^-20 m = 0.95 µm), so by at most half of that.
    void stopGroundDepthFollowsTheDerivedBound() {
        GridSpec grid;
        grid.rows = 3;
        grid.cols = 3;
        grid.width = 1;
        grid.height = 1;
        grid.plane = GridSpec::Plane::XZ;
        grid.origin = Vec3d(-0.5, -9.5, -0.5);
        const double dt = 1e-3;
        Scene scene = fallingScene(*registry_, grid, dt);
        auto ground = create<Collider>(*registry_, "plane");
        ground->params().set("response", std::string("stop"));
        scene.colliders.push_back(ground);
        Simulation sim(scene);

        int contact = 1;
        while (dt * dt * kG * contact * (contact + 1) / 2 < 0.5) ++contact;
        const double depthAtContact = dt * dt * kG * contact * (contact + 1) / 2 - 0.5;
        const double oneStepTravel = dt * (contact * dt * kG);
        QCOMPARE(contact, 319);
        QVERIFY(depthAtContact > 0 && depthAtContact <= oneStepTravel);

        for (int s = 1; s < contact; ++s) sim.step();
        QVERIFY(sim.cloth().x[4].y() > -10);
        sim.step();
        const double measured = -10.0 - double(sim.cloth().x[4].y());
        QVERIFY2(std::abs(measured - depthAtContact) < 2e-6,
                 qPrintable(QString("%1 vs %2").arg(measured).arg(depthAtContact)));
        for (int s = 0; s < 200; ++s) sim.step();
        const double rounding = 200 * std::ldexp(1.0, -21);
        for (std::size_t p = 0; p < 9; ++p) {
            const double depth = -10.0 - double(sim.cloth().x[p].y());
            QVERIFY2(std::abs(depth - (depthAtContact + 200 * dt * dt * kG)) < rounding + 2e-6,
                     qPrintable(QString::number(depth)));
            QCOMPARE(sim.cloth().v[p], Vec3(Vec3::Zero()));
        }
    }

    // A single particle starting at rest on a 30° incline through the origin, contact
    // response, gravity 9.81, dt = 1 ms, 1 s. mu = 0.3 < tan 30° = 0.577: it slides with
    //     a = g (sin 30° - 0.3 cos 30°) = 9.81 (0.5 - 0.25981) = 2.3563 m/s²,
    // so v(1 s) = 2.3563 m/s down the slope; semi-implicit Euler puts it at
    // s_n = dt² a n (n + 1) / 2 = 0.5005 a after 1000 steps. mu = 0.6 > tan 30°: it sticks.
    void inclineSlidesWithCoulombFriction() {
        const double a = kG * (0.5 - 0.3 * std::sqrt(3.0) / 2);
        QVERIFY(std::abs(a - 2.356) < 1e-3);
        Cloth end;
        QVERIFY(slideOnIncline(0.3, end));
        for (Index p : {0, 2}) {  // the two particles that start on the slope
            const Vec3 start = p == 0 ? Vec3(0, 0, 0) : Vec3(0, 0, 1);
            const double speed = double(end.v[p].dot(kDownSlope));
            const double travelled = double((end.x[p] - start).dot(kDownSlope));
            qInfo("mu 0.3: acceleration from velocity %.5f, from position %.5f m/s^2 (expected "
                  "%.5f)",
                  speed / 1.0, travelled / 0.5005, a);
            QVERIFY(std::abs(speed - a) < 0.01 * a);
            QVERIFY(std::abs(travelled / 0.5005 - a) < 0.01 * a);
            // Along the slope only: no normal velocity, nothing sideways.
            QVERIFY(std::abs(end.v[p].dot(kInclineNormal.cast<Real>())) < 1e-4f);
            QVERIFY(std::abs(end.v[p].z()) < 1e-6f);
        }
    }

    void inclineHoldsWhenFrictionExceedsTheSlope() {
        Cloth end;
        QVERIFY(slideOnIncline(0.6, end));
        // From where it rests, the default thickness (5 mm) above the incline.
        const double moved = (end.x[0] - Real(0.005) * kInclineNormal.cast<Real>()).norm();
        qInfo("mu 0.6: moved %.3g m in 1 s (frictionless would be 2.45 m)", moved);
        QVERIFY2(moved < 1e-5, qPrintable(QString::number(moved)));
        QVERIFY(end.v[0].norm() < 1e-5f);
    }

private:
    // A 2 x 2 grid in the xz plane with no springs: four free 1 kg particles, of which 0
    // (at the origin) and 2 (at z = 1) lie on the incline; 1 and 3 fall onto it. Checks after
    // every step that 0 stays on the surface, at the default thickness of 5 mm.
    bool slideOnIncline(double mu, Cloth& end) {
        Scene scene;
        GridSpec grid;
        grid.rows = 2;
        grid.cols = 2;
        grid.width = 1;
        grid.height = 1;
        grid.plane = GridSpec::Plane::XZ;
        grid.origin = Vec3d(0, 0, 0);
        scene.cloth.grid = grid;
        scene.cloth.structural.enabled = false;
        scene.cloth.shear.enabled = false;
        scene.cloth.bend.enabled = false;
        scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
        scene.cloth.mass.value = 1;
        scene.integrator = create<Integrator>(*registry_, "semi_implicit_euler");
        scene.integrator->params().set("dt", 1e-3);
        scene.integrator->params().set("viscosity", 1.0);
        scene.forces.push_back(create<Force>(*registry_, "gravity"));
        auto plane = create<Collider>(*registry_, "plane");
        plane->params().set("point", Vec3d(0, 0, 0));
        plane->params().set("normal", kInclineNormal);
        plane->params().set("response", std::string("contact"));
        plane->params().set("mu", mu);
        scene.colliders.push_back(plane);
        Simulation sim(scene);
        for (int s = 0; s < 1000; ++s) {
            sim.step();
            const Real d = plane->signedDistance(sim.cloth().x[0]) - Real(0.005);
            if (std::abs(d) > 1e-5f) {
                qWarning("step %d: particle 0 is %g m off the incline", s, double(d));
                return false;
            }
        }
        end = sim.cloth();
        return true;
    }
};

QTEST_GUILESS_MAIN(TestPlane)
#include "test_plane.moc"
