// The tutorial's box collider, a SurfaceCollider: the signed distance, the push back to the
// nearest face and the first crossing of a path worked out by hand, both responses (the
// report's stop; contact at the 5 mm thickness with restitution and friction), a cloth edge
// across the box's edge and a cloth triangle over its corner put 5 mm off them, its action
// and refusals; then with the standard plugins in a Simulation: a particle too fast to be
// seen inside a thin wall is stopped on its near side, a moving box pushes a particle ahead
// of it, a cloth dropped on the box ends on its top face, one dropped beside it falls past in
// exact free fall, and on the top Coulomb friction stops a sliding particle after
// v0² / (2 mu g) and holds or lets go of a pushed one as mu g compares with the push. Last,
// the tutorial's scene turns the cloth at the speed where the torques about the axis balance.

#include "TutorialRegistry.h"

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Drawable.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Roles.h>
#include <weft/Scene.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace weft;
using tutorial::test::create;

namespace {

constexpr double kG = 9.81;

std::shared_ptr<Collider> createBox() { return create<Collider>("box", ComponentKind::Collider); }

// Centre (1, 0, 0), half extents (1, 0.5, 2): x in [0, 2], y in [-0.5, 0.5], z in [-2, 2].
std::shared_ptr<Collider> handBox() {
    auto box = createBox();
    box->params().set("center", Vec3d(1, 0, 0));
    box->params().set("half_extents", Vec3d(1, 0.5, 2));
    return box;
}

// One substep of dt from time 0; with `start`, the particles' positions at its start (their
// paths, for the continuous contact), without, only where they end.
void resolveOnce(Collider& collider, Cloth& cloth, Real dt, const std::vector<Vec3>& start = {}) {
    collider.attach(cloth);
    StepContext context;
    context.dt = dt;
    context.startPositions = start;
    collider.resolve(context, cloth);
}

bool near(const Vec3& a, const Vec3& b, Real tolerance = 2e-6f) {
    return (a - b).norm() < tolerance;
}

QByteArray text(const Vec3& v) {
    return QString("(%1, %2, %3)")
        .arg(v.x(), 0, 'g', 9)
        .arg(v.y(), 0, 'g', 9)
        .arg(v.z(), 0, 'g', 9)
        .toUtf8();
}

// A grid of rows x cols free particles in the xz plane at `origin`, `mass` kg each, driven
// by semi-implicit Euler (no viscosity) at dt under gravity, over `box`. Springs only if
// asked: a flat cloth that falls as one body keeps them at rest.
Scene sceneOverBox(const std::shared_ptr<Collider>& box, int rows, double size, const Vec3d& origin,
                   double mass, double dt, bool springs) {
    Scene scene;
    GridSpec grid;
    grid.rows = rows;
    grid.cols = rows;
    grid.width = size;
    grid.height = size;
    grid.plane = GridSpec::Plane::XZ;
    grid.origin = origin;
    scene.cloth.grid = grid;
    scene.cloth.structural.enabled = springs;
    scene.cloth.shear.enabled = springs;
    scene.cloth.bend.enabled = springs;
    scene.cloth.mass.mode = MassSpec::Mode::PerVertex;
    scene.cloth.mass.value = mass;
    scene.integrator = create<Integrator>("semi_implicit_euler", ComponentKind::Integrator);
    scene.integrator->params().set("dt", dt);
    scene.integrator->params().set("viscosity", 1.0);
    scene.forces.push_back(create<Force>("gravity", ComponentKind::Force));
    if (springs) scene.forces.push_back(create<Force>("springs", ComponentKind::Force));
    scene.colliders.push_back(box);
    return scene;
}

// Particle 0 alone: the simulation's cloth without triangles, so without edges.
void dropTriangles(Simulation& sim) { sim.cloth().triangles.clear(); }

// A number as YAML, to the last digit.
std::string number(double value) { return QString::number(value, 'g', 17).toStdString(); }

// Particle 0 of 1 kg at `origin`, at rest, with no force on it: a 2 x 2 grid without springs
// whose other three vertices are 100 m away along x and z, clear of the box; semi-implicit
// Euler without viscosity at dt. The grid's triangles join particle 0 to them by edges that
// pass over the box's edges, which the box keeps off those (SharpFeatures.h): a test of the
// particle alone drops them from its simulation (dropTriangles).
Scene particleScene(const std::string& origin, double dt, const std::string& box) {
    const std::string text =
        "weft: 1\n"
        "cloth:\n"
        "  grid: {rows: 2, cols: 2, width: 100, height: 100, plane: xz, origin: " +
        origin +
        "}\n"
        "  vertex_mass: 1\n"
        "  springs: {structural: false, shear: false, bend: false}\n"
        "integrator: {type: semi_implicit_euler, dt: " +
        number(dt) +
        ", viscosity: 1}\n"
        "colliders:\n"
        "  - " +
        box + "\n";
    try {
        return parseScene(text, "particle.yaml", tutorial::test::registry());
    } catch (const SceneError& e) {
        qFatal("%s", e.what());
    }
    return {};
}

}  // namespace

class TestBox : public QObject {
    Q_OBJECT
private slots:
    void parametersActionAndShape() {
        const std::string origin = tutorial::test::registry().originOf("box");
        QVERIFY2(origin.ends_with("weft_tutorial.so"), origin.c_str());
        auto box = createBox();
        const ParameterSet& params = box->params();
        // The base class declares the response and the motion, then the box its shape.
        QCOMPARE(params.names(),
                 (std::vector<std::string>{"response", "mu", "restitution", "thickness", "velocity",
                                           "angular_velocity", "pivot", "center", "half_extents"}));
        for (const Parameter& p : params.all()) {
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
            QVERIFY2(!p.spec.group.empty(), p.spec.name.c_str());
        }
        QCOMPARE(params.getVec3("center"), Vec3d(0, -1, 0));
        QCOMPARE(params.getVec3("half_extents"), Vec3d(0.5, 0.5, 0.5));
        QCOMPARE(params.getString("response"), std::string("contact"));
        QCOMPARE(params.getReal("mu"), 0.3);
        QCOMPARE(params.getReal("restitution"), 0.0);
        QCOMPARE(params.getReal("thickness"), 0.005);
        for (const char* still : {"velocity", "angular_velocity", "pivot"})
            QCOMPARE(params.getVec3(still), Vec3d(0, 0, 0));
        // Drawn as itself (the Drawable role): every vertex on the box's surface (its signed
        // distance 0), normals outward, and the area 8 (hx hy + hy hz + hz hx) = 28 m^2.
        const auto hand = handBox();
        const Drawable* drawable = roleOf<Drawable>(*hand);
        QVERIFY(drawable);
        const RenderMesh mesh = drawable->renderMesh();
        QCOMPARE(mesh.surface, RenderMesh::Surface::Solid);
        double area = 0;
        for (const auto& t : mesh.triangles) {
            const Vec3& a = mesh.positions[t[0]];
            const Vec3 w = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
            area += 0.5 * double(w.norm());
            // Counter-clockwise seen from outside: the winding agrees with the normal.
            QVERIFY(w.dot(mesh.normals[t[0]]) > 0);
        }
        QVERIFY(std::abs(area - 28) < 1e-4);
        for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
            const Vec3& p = mesh.positions[k];
            QVERIFY(std::abs(hand->signedDistance(p)) < 1e-6f);
            QVERIFY(hand->signedDistance(p + 0.01f * mesh.normals[k]) > 0);
        }
        QVERIFY(box->findAction("move"));
    }

    // Box x in [0, 2], y in [-0.5, 0.5], z in [-2, 2]. Outside: 1.5 m above the top; 2 m beyond
    // the +x face; 1 m beyond both +x and +y, so sqrt 2 from the edge. Inside: the centre is
    // 0.5 m from the top and bottom; 0.9 m in x from the centre is 0.1 m from the +x face;
    // 1.7 m in -z is 0.3 m from the -z face.
    void signedDistanceByHand() {
        auto box = handBox();
        QCOMPARE(box->signedDistance(Vec3(1, 2, 0)), Real(1.5));
        QCOMPARE(box->signedDistance(Vec3(4, 0, 0)), Real(2));
        QVERIFY(std::abs(box->signedDistance(Vec3(3, 1.5f, 0)) - Real(std::sqrt(2.0))) < 1e-6f);
        QCOMPARE(box->signedDistance(Vec3(1, 0, 0)), Real(-0.5));
        QVERIFY(std::abs(box->signedDistance(Vec3(1.9f, 0, 0)) - Real(-0.1)) < 1e-6f);
        QVERIFY(std::abs(box->signedDistance(Vec3(1, 0, -1.7f)) - Real(-0.3)) < 1e-6f);
    }

    // The stop rule (`response: stop`; no thickness): inside goes to the nearest face and
    // stops, velocity and force 0. (1.2, 0.4, 0.1) is 0.1 m under the top (0.8 m from +x,
    // 1.9 m from +z): to (1.2, 0.5, 0.1). (1.95, 0, 0) is 5 cm inside the +x face: to
    // (2, 0, 0). Outside (even 1 mm above the top, within what would be the thickness) or
    // pinned: untouched.
    void stopRuleByHand() {
        auto box = handBox();
        box->params().set("response", std::string("stop"));
        Cloth cloth;
        cloth.addParticle(Vec3(1.2f, 0.4f, 0.1f), 1);
        cloth.addParticle(Vec3(1.95f, 0, 0), 1);
        cloth.addParticle(Vec3(1, 0.6f, 0), 1);
        cloth.addParticle(Vec3(1, 0.501f, 0), 1);
        cloth.addParticle(Vec3(1, 0, 0), 1);
        cloth.pin(4);
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
            cloth.v[p] = Vec3(1, -2, 3);
            cloth.force[p] = Vec3(4, 5, 6);
        }
        const Cloth before = cloth;
        resolveOnce(*box, cloth, 0.01f);
        QVERIFY2(near(cloth.x[0], Vec3(1.2f, 0.5f, 0.1f)), text(cloth.x[0]));
        QVERIFY2(near(cloth.x[1], Vec3(2, 0, 0)), text(cloth.x[1]));
        for (int p : {0, 1}) {
            QCOMPARE(cloth.v[p], Vec3(Vec3::Zero()));
            QCOMPARE(cloth.force[p], Vec3(Vec3::Zero()));
        }
        for (int p : {2, 3, 4}) {
            QCOMPARE(cloth.x[p], before.x[p]);
            QCOMPARE(cloth.v[p], before.v[p]);
            QCOMPARE(cloth.force[p], before.force[p]);
        }
    }

    // Contact (the default), e = 0.5, mu = 0.3, dt = 0.01 s, thickness 5 mm, the plane test's
    // figures on the top face: 1 cm under it with v = (3, -2, 0), out to the thickness,
    // y = 0.505; vn = -2 becomes +1 (|dvn| = 3); friction takes 0.3 × 3 = 0.9 from vt = 3,
    // leaving 2.1, and the step's displacement loses 0.01 × 0.9 = 9 mm along x. On the -z
    // face (normal -z), 1 cm inside, moving in at v = (0, 0, 1): out to z = -2.005,
    // v = (0, 0, -0.5), no friction without sliding. 3 mm above the top, at rest: lifted to
    // 5 mm; 6 mm above: untouched. Thickness 0.1: (2.03, 0.54, 0) is outside, 3 cm beyond +x
    // and 4 cm above, 5 cm from the edge (2, 0.5, z): pushed along (0.6, 0.8, 0) to 10 cm
    // from it, (2.06, 0.58, 0).
    void contactByHand() {
        auto box = handBox();
        box->params().set("restitution", 0.5);
        Cloth cloth;
        cloth.addParticle(Vec3(1, 0.49f, 0), 1);
        cloth.addParticle(Vec3(1, 0, -1.99f), 1);
        cloth.addParticle(Vec3(1, 0.503f, 0), 1);
        cloth.addParticle(Vec3(1, 0.506f, 0), 1);
        cloth.v[0] = Vec3(3, -2, 0);
        cloth.v[1] = Vec3(0, 0, 1);
        resolveOnce(*box, cloth, 0.01f);
        QVERIFY2(near(cloth.x[0], Vec3(0.991f, 0.505f, 0)), text(cloth.x[0]));
        QVERIFY2(near(cloth.v[0], Vec3(2.1f, 1, 0), 1e-5f), text(cloth.v[0]));
        QVERIFY2(near(cloth.x[1], Vec3(1, 0, -2.005f)), text(cloth.x[1]));
        QVERIFY2(near(cloth.v[1], Vec3(0, 0, -0.5f)), text(cloth.v[1]));
        QVERIFY2(near(cloth.x[2], Vec3(1, 0.505f, 0)), text(cloth.x[2]));
        QCOMPARE(cloth.v[2], Vec3(Vec3::Zero()));
        QCOMPARE(cloth.x[3], Vec3(1, 0.506f, 0));

        box->params().set("thickness", 0.1);
        Cloth edge;
        edge.addParticle(Vec3(2.03f, 0.54f, 0), 1);
        resolveOnce(*box, edge, 0.01f);
        QVERIFY2(near(edge.x[0], Vec3(2.06f, 0.58f, 0), 1e-5f), text(edge.x[0]));
        // Just beyond the rounded edge (11 cm away along the same direction): untouched.
        edge.x[0] = Vec3(2.066f, 0.588f, 0);
        resolveOnce(*box, edge, 0.01f);
        QCOMPARE(edge.x[0], Vec3(2.066f, 0.588f, 0));
    }

    // A cloth edge across the edge (2, 0.5, z), from 6 mm above the top to 6 mm beside the +x
    // face, each end 2 cm from the edge (the third corner of its triangle pinned far away):
    // it cuts the corner, its middle (1.993, 0.493, 0) 9.9 mm inside. Contact per particle
    // leaves both ends alone (they are beyond the thickness); the edge's contact puts the
    // middle 5 mm outside the edge along (1, 1, 0) / sqrt(2), moving both ends by
    // (9.9 + 5) mm / sqrt(2) = 10.536 mm along x and along y, and takes away their approach
    // at (-1, -1, 0) m/s.
    void aClothEdgeAcrossTheBoxEdgeIsPutOffIt() {
        auto box = handBox();
        Cloth cloth;
        cloth.addParticle(Vec3(1.98f, 0.506f, 0), 1);
        cloth.addParticle(Vec3(2.006f, 0.48f, 0), 1);
        cloth.addParticle(Vec3(3, 1.5f, 0), 1);
        cloth.triangles.add(0, 1, 2);
        cloth.pin(2);
        cloth.v[0] = cloth.v[1] = Vec3(-1, -1, 0);
        resolveOnce(*box, cloth, 0.01f);
        const Real move = (0.005f + 0.014f / std::sqrt(2.0f)) / std::sqrt(2.0f);
        QVERIFY2(near(cloth.x[0], Vec3(1.98f + move, 0.506f + move, 0), 1e-6f), text(cloth.x[0]));
        QVERIFY2(near(cloth.x[1], Vec3(2.006f + move, 0.48f + move, 0), 1e-6f), text(cloth.x[1]));
        QCOMPARE(cloth.x[2], Vec3(3, 1.5f, 0));
        QVERIFY2(near(cloth.v[0], Vec3::Zero(), 1e-5f), text(cloth.v[0]));
        QVERIFY2(near(cloth.v[1], Vec3::Zero(), 1e-5f), text(cloth.v[1]));
        // Once off it, the edge stays where it is.
        const Cloth after = cloth;
        resolveOnce(*box, cloth, 0.01f);
        QVERIFY2(near(cloth.x[0], after.x[0], 1e-6f), text(cloth.x[0]));
        QVERIFY2(near(cloth.x[1], after.x[1], 1e-6f), text(cloth.x[1]));
    }

    // A cloth triangle 20 cm across over the corner (2, 0.5, 2), its plane square to the
    // corner's diagonal n = (1, 1, 1) / sqrt(3) and 3 mm from it, its corners and edges
    // centimetres away from the box: only the corner comes near, to the middle of the
    // triangle. The corner's contact moves the three vertices alike by 2 mm along n, so that
    // the plane passes 5 mm from the corner, and takes away their approach at -n.
    void aClothTriangleOverTheBoxCornerIsPutOffIt() {
        auto box = handBox();
        const Vec3 corner(2, 0.5f, 2), n = Vec3(1, 1, 1).normalized();
        const Vec3 u = Vec3(1, -1, 0).normalized(), w = n.cross(u);
        Cloth cloth;
        for (int k = 0; k < 3; ++k) {
            const Real angle = Real(2.0943951) * Real(k);
            cloth.addParticle(corner + 0.003f * n +
                                  0.1f * (std::cos(angle) * u + std::sin(angle) * w),
                              1);
            cloth.v[std::size_t(k)] = -n;
        }
        cloth.triangles.add(0, 1, 2);
        const Cloth before = cloth;
        resolveOnce(*box, cloth, 0.01f);
        for (std::size_t k = 0; k < 3; ++k) {
            QVERIFY2(near(cloth.x[k], before.x[k] + 0.002f * n, 1e-6f), text(cloth.x[k]));
            QVERIFY2(near(cloth.v[k], Vec3::Zero(), 1e-5f), text(cloth.v[k]));
        }
    }

    // Paths over one substep of 0.01 s (mu 0, so that friction leaves the figures alone).
    // From (1.5, 1, 0) to (0.5, -1, 0): in the box's frame from (0.5, 1, 0) along
    // (-1, -2, 0), inside the x slab [-1, 1] for s in [-0.5, 1.5] and the y slab [-0.5, 0.5]
    // for s in [0.25, 0.75]: it enters through the top at s = 0.25, at (1.25, 0.5, 0), and is
    // put there at the thickness, (1.25, 0.505, 0), keeping v = (-100, 0, 0) of
    // (-100, -200, 0). From (-0.5, 1, 0) to (0.5, 0.6, 0) it passes over the box: untouched.
    // From (-0.5, 0.2, 0) to (2.5, 0.2, 0) it goes right through the 2 m of the box: caught
    // at the -x face, (-0.005, 0.2, 0), with v = (300, 0, 0) removed; but without the path
    // (a collider that sees only where particles end) it is not touched, being 0.5 m beyond
    // the +x face.
    void firstCrossingByHand() {
        auto box = handBox();
        box->params().set("mu", 0.0);
        Cloth cloth;
        cloth.addParticle(Vec3(0.5f, -1, 0), 1);
        cloth.addParticle(Vec3(0.5f, 0.6f, 0), 1);
        cloth.addParticle(Vec3(2.5f, 0.2f, 0), 1);
        cloth.v[0] = Vec3(-100, -200, 0);
        cloth.v[1] = Vec3(100, -40, 0);
        cloth.v[2] = Vec3(300, 0, 0);
        const Cloth end = cloth;
        resolveOnce(*box, cloth, 0.01f,
                    {Vec3(1.5f, 1, 0), Vec3(-0.5f, 1, 0), Vec3(-0.5f, 0.2f, 0)});
        QVERIFY2(near(cloth.x[0], Vec3(1.25f, 0.505f, 0)), text(cloth.x[0]));
        QVERIFY2(near(cloth.v[0], Vec3(-100, 0, 0), 1e-4f), text(cloth.v[0]));
        QCOMPARE(cloth.x[1], end.x[1]);
        QCOMPARE(cloth.v[1], end.v[1]);
        QVERIFY2(near(cloth.x[2], Vec3(-0.005f, 0.2f, 0)), text(cloth.x[2]));
        QVERIFY2(near(cloth.v[2], Vec3(0, 0, 0), 1e-4f), text(cloth.v[2]));

        Cloth endOnly = end;
        resolveOnce(*box, endOnly, 0.01f);
        QCOMPARE(endOnly.x[2], end.x[2]);
        QCOMPARE(endOnly.v[2], end.v[2]);
    }

    // A wall 10 cm thick (x in [-0.05, 0.05]) and a particle 0.2 m before it at 20 m/s, one
    // step of 1/60 s: it would end at x = -0.2 + 20/60 = 0.133 m, 8.3 cm past the wall, and
    // is stopped on the near side instead, at the thickness, x = -0.055, at rest.
    void aFastParticleIsStoppedOnTheNearSide() {
        Scene scene =
            particleScene("[-0.2, 0, 0]", 1.0 / 60,
                          "{type: box, center: [0, 0, 0], half_extents: [0.05, 0.5, 0.5]}");
        Simulation sim(scene);
        dropTriangles(sim);
        sim.cloth().v[0] = Vec3(20, 0, 0);
        sim.step();
        const Vec3 x = sim.cloth().x[0];
        QVERIFY2(near(x, Vec3(-0.055f, 0, 0), 1e-5f), text(x));
        QVERIFY2(sim.cloth().v[0].norm() < 1e-4f, text(sim.cloth().v[0]));
    }

    // A slab 10 cm thick under a particle at rest at the origin (top at y = -0.05), rising at
    // 1 m/s for 1 s in steps of 1 ms: it reaches the particle at 45 ms and lifts it at the
    // thickness, so at 1 s, with the top at 0.95, the particle is at 0.955 moving at 1 m/s.
    // At 20 m/s, one step of 1/60 s takes the top from -0.05 to 0.283, past the particle and
    // beyond (the bottom ends at 0.183): the particle is swept ahead, at 0.288, at 20 m/s.
    void aMovingBoxPushesAParticle_data() {
        QTest::addColumn<double>("speed");
        QTest::addColumn<double>("dt");
        QTest::addColumn<int>("steps");
        QTest::addColumn<double>("y");
        QTest::newRow("1 m/s for 1 s") << 1.0 << 1e-3 << 1000 << 0.955;
        QTest::newRow("20 m/s, one step") << 20.0 << 1.0 / 60 << 1 << -0.05 + 20.0 / 60 + 0.005;
    }
    void aMovingBoxPushesAParticle() {
        QFETCH(double, speed);
        QFETCH(double, dt);
        QFETCH(int, steps);
        QFETCH(double, y);
        Scene scene = particleScene("[0, 0, 0]", dt,
                                    "{type: box, center: [0, -0.1, 0], half_extents: [0.5, "
                                    "0.05, 0.5], velocity: [0, " +
                                        number(speed) + ", 0]}");
        Simulation sim(scene);
        dropTriangles(sim);
        for (int s = 0; s < steps; ++s) sim.step();
        const Vec3 x = sim.cloth().x[0];
        qInfo("particle at y = %.5f m (expected %.5f), %.4f m/s", double(x.y()), y,
              double(sim.cloth().v[0].y()));
        QVERIFY2(std::abs(double(x.y()) - y) < 1e-4 && x.x() == 0 && x.z() == 0, text(x));
        QVERIFY2(near(sim.cloth().v[0], Vec3(0, Real(speed), 0), 1e-3f), text(sim.cloth().v[0]));
    }

    void moveActionMovesTheBox() {
        auto box = handBox();
        Cloth cloth;
        ActionContext context{cloth, 0.0};
        const auto revision = box->params().revision();
        ActionArgs args;
        args["offset"] = Vec3d(0, 1, 0);
        box->invoke("move", context, args);
        QCOMPARE(box->params().getVec3("center"), Vec3d(1, 1, 0));
        QVERIFY(box->params().revision() > revision);
        QCOMPARE(box->signedDistance(Vec3(1, 2, 0)), Real(0.5));  // the top is now at y = 1.5
        // The editor draws the box where it now is: its mesh's centre moved with it.
        const Drawable* drawable = roleOf<Drawable>(*box);
        QVERIFY(drawable->renderRevision() > revision);
        Vec3 centre = Vec3::Zero();
        const RenderMesh mesh = drawable->renderMesh();
        for (const Vec3& p : mesh.positions) centre += p / Real(mesh.positions.size());
        QVERIFY((centre - Vec3(1, 1, 0)).norm() < 1e-6f);
    }

    // Mid-run the box jumps: a 1 kg particle resting on the top of the default box centred
    // at the origin (y = 0.505, gravity, dt = 1 ms) is 9.5 cm inside it once the box is moved
    // up by 0.1 m, and the next step puts it out through the top at the thickness, at
    // y = 0.605, its falling velocity removed: at rest, not flung up at 0.1 m / 1 ms.
    void moveMidRunJumpsTheBox() {
        auto box = createBox();
        box->params().set("center", Vec3d(0, 0, 0));
        Scene scene = sceneOverBox(box, 2, 0.2, Vec3d(0, 0.505, 0), 1.0, 1e-3, false);
        Simulation sim(scene);
        for (int s = 0; s < 10; ++s) sim.step();
        QVERIFY2(near(sim.cloth().x[0], Vec3(0, 0.505f, 0), 1e-5f), text(sim.cloth().x[0]));
        ActionContext context{sim.cloth(), sim.time()};
        ActionArgs args;
        args["offset"] = Vec3d(0, 0.1, 0);
        box->invoke("move", context, args);
        QVERIFY(std::abs(box->signedDistance(Vec3(0, 0.7f, 0)) - Real(0.1)) < 1e-6f);  // top 0.6
        sim.step();
        QVERIFY2(near(sim.cloth().x[0], Vec3(0, 0.605f, 0), 1e-5f), text(sim.cloth().x[0]));
        QVERIFY2(sim.cloth().v[0].norm() < 1e-6f, text(sim.cloth().v[0]));
    }

    void aFlatBoxIsRefused() {
        auto box = createBox();
        box->params().set("half_extents", Vec3d(1, 0, 1));
        Cloth cloth;
        cloth.addParticle(Vec3::Zero(), 1);
        try {
            box->attach(cloth);
            QFAIL("a zero half extent was accepted");
        } catch (const ParameterError& e) {
            QVERIFY2(QString(e.what()).startsWith("box.half_extents"), e.what());
        }
        QVERIFY(roleOf<Drawable>(*box)->renderMesh().empty());  // nothing to draw
    }

    // A flat 3 x 3 cloth, 0.4 m square, 0.5 m above the top of the box centred at the origin
    // (half extents 0.5 m, top at y = 0.5), falls as one body onto the top and stays there:
    // after 2 s (dt = 1 ms) every particle is on the top face (to 10 µm) under the report's
    // rule, at the thickness above it (y = 0.505) under contact, where it started in x and z,
    // at rest.
    void droppedClothEndsOnTheTopFace_data() {
        QTest::addColumn<QString>("response");
        QTest::newRow("stop") << "stop";
        QTest::newRow("contact") << "contact";
    }
    void droppedClothEndsOnTheTopFace() {
        QFETCH(QString, response);
        auto box = createBox();
        box->params().set("center", Vec3d(0, 0, 0));
        box->params().set("response", response.toStdString());
        Scene scene = sceneOverBox(box, 3, 0.4, Vec3d(-0.2, 1.0, -0.2), 0.01, 1e-3, true);
        Simulation sim(scene);
        const Cloth start = sim.cloth();
        const Real top = response == "stop" ? Real(0.5) : Real(0.505);
        for (int s = 0; s < 2000; ++s) sim.step();
        for (std::size_t p = 0; p < sim.cloth().particleCount(); ++p) {
            const Vec3& x = sim.cloth().x[p];
            QVERIFY2(std::abs(x.y() - top) < 1e-5f, text(x));
            QVERIFY2(std::abs(x.x() - start.x[p].x()) < 1e-5f &&
                         std::abs(x.z() - start.x[p].z()) < 1e-5f,
                     text(x));
            QVERIFY2(sim.cloth().v[p].norm() < 1e-4f, text(sim.cloth().v[p]));
        }
    }

    // Beside the box (x from 0.7 m, the box ends at 0.5) nothing touches the particles: after
    // n steps of semi-implicit Euler from rest they have dropped exactly dt² g n (n + 1) / 2
    // (4.9099 m after 1000 steps of 1 ms), far below the box's bottom at y = -0.5.
    void clothBesideTheBoxFallsPast() {
        auto box = createBox();
        box->params().set("center", Vec3d(0, 0, 0));
        box->params().set("response", std::string("contact"));
        Scene scene = sceneOverBox(box, 2, 0.1, Vec3d(0.7, 1.0, -0.05), 0.01, 1e-3, false);
        Simulation sim(scene);
        for (int s = 0; s < 1000; ++s) sim.step();
        const double drop = 1e-6 * kG * 1000 * 1001 / 2;
        for (const Vec3& x : sim.cloth().x)
            QVERIFY2(std::abs(double(x.y()) - (1.0 - drop)) < 1e-4, text(x));
    }

    // A particle sliding on the top, at the thickness above it (y = 0.505), at v0 = 2 m/s with
    // mu = 0.4 decelerates at mu g = 3.924 m/s² and stops after v0² / (2 mu g) = 0.50968 m
    // (semi-implicit Euler falls short of it by at most v0 dt = 2 mm at dt = 1 ms), then
    // stays: friction never reverses it.
    void slidingStopsAfterTheCoulombDistance() {
        auto box = createBox();
        box->params().set("center", Vec3d(0, 0, 0));
        box->params().set("half_extents", Vec3d(2, 0.5, 2));
        box->params().set("mu", 0.4);
        Scene scene = sceneOverBox(box, 2, 0.2, Vec3d(0, 0.505, 0), 1.0, 1e-3, false);
        Simulation sim(scene);
        for (Vec3& v : sim.cloth().v) v = Vec3(2, 0, 0);
        const Cloth start = sim.cloth();
        const double expected = 2.0 * 2.0 / (2 * 0.4 * kG);
        QVERIFY(std::abs(expected - 0.50968) < 1e-5);
        for (int s = 0; s < 1000; ++s) {
            sim.step();
            QVERIFY2(std::abs(sim.cloth().x[0].y() - 0.505f) < 1e-5f, text(sim.cloth().x[0]));
        }
        const double travelled = double(sim.cloth().x[0].x() - start.x[0].x());
        qInfo("stopped after %.5f m (v0^2 / (2 mu g) = %.5f m)", travelled, expected);
        QVERIFY(travelled < expected && travelled > expected - 2e-3);
        const Vec3 stopped = sim.cloth().x[0];
        for (int s = 0; s < 100; ++s) sim.step();
        QCOMPARE(sim.cloth().v[0], Vec3(Vec3::Zero()));
        QVERIFY2(near(sim.cloth().x[0], stopped, 1e-6f), text(sim.cloth().x[0]));
    }

    // On the top at the thickness, the standard wind pushes each 1 kg particle with 2 N along
    // x. With mu = 0.1 friction
    // takes mu g = 0.981 N: it slides with a = 2 - 0.981 = 1.019 m/s², v(1 s) = 1.019 m/s.
    // With mu = 0.5 friction could take 4.905 N, more than the push: it does not move.
    void pushedParticleSlidesOrSticks_data() {
        QTest::addColumn<double>("mu");
        QTest::addColumn<double>("speed");
        QTest::newRow("mu 0.1 slides") << 0.1 << 2.0 - 0.1 * kG;
        QTest::newRow("mu 0.5 sticks") << 0.5 << 0.0;
    }
    void pushedParticleSlidesOrSticks() {
        QFETCH(double, mu);
        QFETCH(double, speed);
        auto box = createBox();
        box->params().set("center", Vec3d(0, 0, 0));
        box->params().set("half_extents", Vec3d(2, 0.5, 2));
        box->params().set("mu", mu);
        Scene scene = sceneOverBox(box, 2, 0.2, Vec3d(0, 0.505, 0), 1.0, 1e-3, false);
        auto wind = create<Force>("wind", ComponentKind::Force);
        wind->params().set("force", Vec3d(2, 0, 0));
        scene.forces.push_back(wind);
        Simulation sim(scene);
        const Cloth start = sim.cloth();
        for (int s = 0; s < 1000; ++s) sim.step();
        const double v = sim.cloth().v[0].x();
        qInfo("mu %.1f: v(1 s) = %.5f m/s (expected %.5f)", mu, v, speed);
        QVERIFY(std::abs(v - speed) < 0.005 * 2);
        QVERIFY(std::abs(sim.cloth().v[0].y()) < 1e-6f);
        if (speed == 0) QVERIFY2(near(sim.cloth().x[0], start.x[0], 1e-5f), text(sim.cloth().x[0]));
    }

    // The tutorial's scene: a flat cloth lands on the box top and the vortex turns it
    // against Coulomb friction and the drag of the air (air_drag c plus the integrator's
    // damping_rate k, a drag m k per particle). Turning as one body at omega, the torques
    // about the axis balance when
    //     sum rho F(rho) = mu g sum m rho + omega sum (c + m k) rho²,
    // F the vortex force at distance rho (rankine), so the angular momentum tends to
    // L = omega sum m rho² (0.0607 kg m²/s), approached with the time constant
    // m / (c + m k) = 0.44 s: within 2 % at 2.9 s (the cloth is not quite rigid). The event
    // at 3 s reverses the vortex: at 5.9 s L is as large the other way. Meanwhile the cloth
    // stays on the top face, at its thickness.
    void theTutorialSceneTurnsAtTheTorqueBalance() {
        Scene scene;
        try {
            scene = loadScene(tutorial::test::besideTest(TUTORIAL_SOURCE_DIR "/tutorial.yaml"),
                              tutorial::test::registry());
        } catch (const SceneError& e) {
            QFAIL(e.what());
        }
        Simulation sim(scene);
        auto component = [&](const char* name) {
            Component* c = scene.find(name);
            if (!c) qFatal("the tutorial scene has no %s", name);
            return c;
        };
        const ParameterSet& vortex = component("vortex")->params();
        QCOMPARE(vortex.getString("profile"), std::string("rankine"));
        QCOMPARE(vortex.getReal("falloff"), 0.0);
        QCOMPARE(vortex.getVec3("axis"), Vec3d(0, 1, 0));
        const double s = vortex.getReal("strength"), R = vortex.getReal("radius");
        const double mu = component("box")->params().getReal("mu");
        const double c = component("air_drag")->params().getReal("coefficient");
        const double k = scene.integrator->params().getReal("damping_rate");
        const double g = component("gravity")->params().getVec3("g").norm();
        const Collider* box = scene.colliders.front().get();

        const Cloth& cloth = sim.cloth();
        double drive = 0, friction = 0, drag = 0, inertia = 0;
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
            const double rho = std::hypot(double(cloth.x[p].x()), double(cloth.x[p].z()));
            const double m = cloth.mass[p];
            drive += rho * (rho <= R ? s * rho / R : s * R / rho);
            friction += mu * g * m * rho;
            drag += (c + m * k) * rho * rho;
            inertia += m * rho * rho;
        }
        const double terminal = inertia * (drive - friction) / drag;
        QVERIFY(terminal > 0);

        auto angularMomentum = [&] {
            double L = 0;
            for (std::size_t p = 0; p < cloth.particleCount(); ++p)
                L += cloth.mass[p] * cloth.x[p].cast<double>().cross(cloth.v[p].cast<double>()).y();
            return L;
        };
        auto runTo = [&](double t) {
            while (sim.time() + 1e-9 < t) {
                sim.step();
                if (sim.time() < 0.5) continue;  // still landing
                for (const Vec3& x : cloth.x)
                    QVERIFY2(std::abs(box->signedDistance(x) - Real(0.01)) < 2e-3f, text(x));
            }
        };
        runTo(2.9);
        const double before = angularMomentum();
        runTo(5.9);
        const double after = angularMomentum();
        qInfo("angular momentum about +y: %.5f at 2.9 s, %.5f at 5.9 s; torque balance %.5f kg "
              "m^2/s",
              before, after, terminal);
        QVERIFY(std::abs(before - terminal) < 0.02 * terminal);
        QVERIFY(std::abs(after + terminal) < 0.02 * terminal);
    }
};

QTEST_GUILESS_MAIN(TestBox)
#include "test_box.moc"
