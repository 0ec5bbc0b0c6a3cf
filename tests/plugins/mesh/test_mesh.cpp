// The mesh collider: a closed mesh is a solid with a signed distance and an inside, an open
// one a two-sided sheet; the placement (scale, then rotate X, Y, Z in degrees, then translate)
// puts it where Blender would; continuous contact stops a fast particle at a thin plate on
// the side it came from; friction on a tilted mesh matches the plane collider and the incline
// law; the editor draws exactly the surface the particles meet.

#include "CreateComponent.h"
#include "ParticleScene.h"
#include "RenderMeshChecks.h"
#include "TestSupport.h"

#include <weft/Collider.h>
#include <weft/Drawable.h>
#include <weft/Registry.h>
#include <weft/Roles.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

using namespace weft;

namespace {

constexpr double kG = 9.81;

// An axis-aligned box as OBJ text, faces counter-clockwise seen from outside.
std::string boxObj(const Vec3d& low, const Vec3d& high) {
    std::string text;
    for (int i = 0; i < 8; ++i) {
        const Vec3d p((i & 1) ? high.x() : low.x(), (i & 2) ? high.y() : low.y(),
                      (i & 4) ? high.z() : low.z());
        text += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                std::to_string(p.z()) + "\n";
    }
    text += "f 1 5 7 3\nf 2 4 8 6\nf 1 2 6 5\nf 3 7 8 4\nf 1 3 4 2\nf 5 6 8 7\n";
    return text;
}

// The particle scene (ParticleScene.h) written in the folder `dir`, where its mesh files are.
Scene particleScene(const QString& dir, const std::string& origin, double dt,
                    const std::string& colliders, bool gravity) {
    return test::particleScene(origin, dt, colliders, gravity, (dir + "/scene.yaml").toStdString());
}

void write(const QString& file, const std::string& text) {
    std::ofstream(file.toStdString()) << text;
}

}  // namespace

class TestMesh : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        // A plate 1 m square and 5 mm thick, its top at y = 0; one open triangle.
        write(dir_.filePath("plate.obj"), boxObj(Vec3d(-0.5, -0.005, -0.5), Vec3d(0.5, 0, 0.5)));
        write(dir_.filePath("triangle.obj"), "v -1 0 -1\nv 1 0 -1\nv 0 0 1\nf 1 3 2\n");
        // A 4 m square quad on y = 0, for the incline.
        write(dir_.filePath("quad.obj"), "v -2 0 -2\nv 2 0 -2\nv 2 0 2\nv -2 0 2\nf 1 4 3 2\n");
    }

    // The shipped table: five closed boxes; the top's upper face is at 0.76 m.
    void theTableIsASolidWithADistance() {
        auto table = test::create<Collider>(test::plugins(), "mesh");
        table->params().set("file", test::scenePath("meshes/table.obj"));
        Cloth cloth;
        table->attach(cloth);
        QCOMPARE(table->signedDistance(Vec3(0, 1, 0)), Real(0.24));
        QVERIFY(std::abs(table->signedDistance(Vec3(0, 0.74f, 0)) + Real(0.02)) < 1e-6f);
        QVERIFY(std::abs(table->signedDistance(Vec3(0.6f, 0.76f, 0)) - Real(0.1)) < 1e-6f);
        // Drawn as it is: the area of five boxes, every vertex on the surface.
        const Drawable* drawable = roleOf<Drawable>(*table);
        QVERIFY(drawable);
        const RenderMesh mesh = drawable->renderMesh();
        const double top = 2 * 1.0 * 1.0 + 4 * 1.0 * 0.04;
        const double legs = 4 * (2 * 0.05 * 0.05 + 4 * 0.05 * 0.719);
        QVERIFY(std::abs(test::renderMeshArea(mesh) - (top + legs)) < 1e-4);
        // Every vertex drawn where the surface is, normals outward: a single thin box (the
        // check's probe, 1 cm along the normal, would reach across the table's 1 mm gaps).
        auto plate = test::create<Collider>(test::plugins(), "mesh");
        plate->params().set("file", dir_.filePath("plate.obj").toStdString());
        plate->attach(cloth);
        QVERIFY(test::drawsSurfaceOf(roleOf<Drawable>(*plate)->renderMesh(), *plate, 1e-5f));
    }

    // Scale 2 along x, rotate 90° about z, translate (0, 1, 0): the plate's corner (0.5, 0,
    // 0.5) goes to (1, 0, 0.5), then to (0, 1, 0.5), then to (0, 2, 0.5).
    void thePlacementScalesRotatesThenTranslates() {
        auto plate = test::create<Collider>(test::plugins(), "mesh");
        plate->params().set("file", dir_.filePath("plate.obj").toStdString());
        plate->params().set("scale", Vec3d(2, 1, 1));
        plate->params().set("rotate", Vec3d(0, 0, 90));
        plate->params().set("translate", Vec3d(0, 1, 0));
        Cloth cloth;
        plate->attach(cloth);
        QVERIFY(std::abs(plate->signedDistance(Vec3(0, 2, 0.5f))) < 1e-5f);
        // The top face now faces -x: 1 cm on that side is 1 cm out.
        QVERIFY(std::abs(plate->signedDistance(Vec3(-0.01f, 1.5f, 0)) - Real(0.01)) < 1e-5f);
    }

    // 20 m/s at a 5 mm plate, one step of 1/60 s (the particle would end 13 cm below it):
    // from above it stops thickness above the top, from below thickness below the bottom.
    void aFastParticleStopsOnItsSideOfAThinPlate_data() {
        QTest::addColumn<double>("from");
        QTest::addColumn<double>("stopsAt");
        QTest::newRow("from above") << 0.2 << 0.005;
        QTest::newRow("from below") << -0.205 << -0.01;
    }
    void aFastParticleStopsOnItsSideOfAThinPlate() {
        QFETCH(double, from);
        QFETCH(double, stopsAt);
        Scene scene = particleScene(dir_.path(), "[0, " + std::to_string(from) + ", 0]", 1.0 / 60,
                                    "  - {type: mesh, file: plate.obj}\n", false);
        Simulation simulation(scene);
        simulation.cloth().v[0] = Vec3(0, from > 0 ? -20 : 20, 0);
        simulation.step();
        const Vec3 x = simulation.cloth().x[0];
        qInfo("stops at y = %.6f m", double(x.y()));
        QVERIFY(std::abs(double(x.y()) - stopsAt) < 1e-5);
        QVERIFY(std::abs(simulation.cloth().v[0].y()) < 1e-4f);
    }

    // A single open triangle: a particle falling onto it from above rests thickness above
    // it, and one thrown up through it from below stays below.
    void anOpenTriangleIsTwoSided() {
        Scene scene = particleScene(dir_.path(), "[0, 0.1, 0]", 1e-3,
                                    "  - {type: mesh, file: triangle.obj}\n", true);
        Simulation simulation(scene);
        for (int s = 0; s < 1000; ++s) simulation.step();
        QVERIFY(std::abs(simulation.cloth().x[0].y() - Real(0.005)) < 1e-5f);

        Scene below = particleScene(dir_.path(), "[0, -0.1, 0]", 1.0 / 60,
                                    "  - {type: mesh, file: triangle.obj}\n", false);
        Simulation up(below);
        up.cloth().v[0] = Vec3(0, 30, 0);
        up.step();
        QVERIFY(std::abs(up.cloth().x[0].y() + Real(0.005)) < 1e-5f);
    }

    // A particle at rest on a 30° incline, mu = 0.3, dt = 1 ms, 1 s: the incline as a mesh
    // (a quad rotated about z) and as a plane give the same slide, which is the incline law
    // a = g (sin 30° - mu cos 30°) = 2.3563 m/s^2.
    void anInclineMeshSlidesLikeThePlane() {
        const double a = kG * (0.5 - 0.3 * std::sqrt(3.0) / 2);
        const Vec3 normal(-0.5f, Real(std::sqrt(3.0) / 2), 0);  // the quad's +y turned by 30°
        const std::string start = "[" + std::to_string(0.005 * normal.x()) + ", " +
                                  std::to_string(0.005 * normal.y()) + ", 0]";
        Scene onMesh =
            particleScene(dir_.path(), start, 1e-3,
                          "  - {type: mesh, file: quad.obj, rotate: [0, 0, 30], mu: 0.3}\n", true);
        Scene onPlane = particleScene(dir_.path(), start, 1e-3,
                                      "  - {type: plane, point: [0, 0, 0], normal: [-0.5, "
                                      "0.8660254037844386, 0], mu: 0.3}\n",
                                      true);
        Simulation mesh(onMesh), plane(onPlane);
        for (int s = 0; s < 1000; ++s) {
            mesh.step();
            plane.step();
        }
        const Vec3 downSlope = Vec3(Real(std::sqrt(3.0) / 2), 0.5f, 0) * Real(-1);
        const double meshSpeed = double(mesh.cloth().v[0].dot(downSlope));
        const double planeSpeed = double(plane.cloth().v[0].dot(downSlope));
        qInfo("after 1 s: mesh %.5f m/s, plane %.5f m/s, law %.5f m/s", meshSpeed, planeSpeed, a);
        QVERIFY(std::abs(meshSpeed - planeSpeed) < 1e-3 * a);
        QVERIFY(std::abs(meshSpeed - a) < 0.01 * a);
        QVERIFY((mesh.cloth().x[0] - plane.cloth().x[0]).norm() < 1e-3f);
    }

    void aZeroScaleIsRefused() {
        auto plate = test::create<Collider>(test::plugins(), "mesh");
        plate->params().set("file", dir_.filePath("plate.obj").toStdString());
        plate->params().set("scale", Vec3d(1, 0, 1));
        Cloth cloth;
        try {
            plate->attach(cloth);
            QFAIL("a zero scale was accepted");
        } catch (const ParameterError& error) {
            QCOMPARE(error.parameter(), std::string("scale"));
        }
    }
};

QTEST_GUILESS_MAIN(TestMesh)
#include "test_mesh.moc"
