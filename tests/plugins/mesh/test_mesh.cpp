// The mesh collider: a closed mesh is a solid with a signed distance and an inside, an open
// one a two-sided sheet; the placement (scale, then rotate X, Y, Z in degrees, then translate)
// puts it where Blender would; continuous contact stops a fast particle at a thin plate on
// the side it came from; friction on a tilted mesh matches the plane collider and the incline
// law; the editor draws exactly the surface the particles meet.

#include "BoxGap.h"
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
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace weft;

namespace {

constexpr double kG = 9.81;

// Axis-aligned boxes as OBJ text, one after the other, faces counter-clockwise seen from
// outside. Boxes that share corners share vertices (the loader welds equal positions).
std::string boxesObj(const std::vector<test::AlignedBox>& boxes) {
    std::string vertices, faces;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
        for (const Vec3d& p : test::boxCorners(boxes[b]))
            vertices += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                        std::to_string(p.z()) + "\n";
        for (const char* face :
             {"1 5 7 3", "2 4 8 6", "1 2 6 5", "3 7 8 4", "1 3 4 2", "5 6 8 7"}) {
            faces += "f";
            for (const char* c = face; *c; ++c)
                if (*c != ' ') faces += " " + std::to_string(8 * b + std::size_t(*c - '0'));
            faces += "\n";
        }
    }
    return vertices + faces;
}

std::string boxObj(const Vec3d& low, const Vec3d& high) { return boxesObj({{low, high}}); }

// The distance from p to the union of the boxes outside it, or minus a positive number inside.
double unionDistance(const std::vector<test::AlignedBox>& boxes, const Vec3d& p) {
    double outside = std::numeric_limits<double>::infinity();
    for (const auto& box : boxes) {
        if ((p.array() > box.low.array()).all() && (p.array() < box.high.array()).all()) return -1;
        outside = std::min(outside, (p - p.cwiseMax(box.low).cwiseMin(box.high)).norm());
    }
    return outside;
}

// The distance from p to the nearest face plane of any box (0 on one).
double nearestPlane(const std::vector<test::AlignedBox>& boxes, const Vec3d& p) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& box : boxes)
        for (int a = 0; a < 3; ++a)
            nearest =
                std::min({nearest, std::abs(p[a] - box.low[a]), std::abs(p[a] - box.high[a])});
    return nearest;
}

// The particle scene (ParticleScene.h) written in the folder `dir`, where its mesh files are.
Scene particleScene(const QString& dir, const std::string& origin, double dt,
                    const std::string& colliders, bool gravity) {
    return test::particleScene(origin, dt, colliders, gravity, (dir + "/scene.yaml").toStdString());
}

void write(const QString& file, const std::string& text) {
    std::ofstream(file.toStdString()) << text;
}

// Two solids of two boxes: 0, a beam 0.5 m square going 0.2 m into the side of a 1 m cube;
// 1, two 1 m cubes side by side, sharing the face x = 1.
std::vector<test::AlignedBox> partsLayout(int layout) {
    const test::AlignedBox cube{Vec3d(0, 0, 0), Vec3d(1, 1, 1)};
    if (layout == 0) return {cube, {Vec3d(0.8, 0.25, 0.25), Vec3d(1.8, 0.75, 0.75)}};
    return {cube, {Vec3d(1, 0, 0), Vec3d(2, 1, 1)}};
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

    // The shipped table: five closed boxes, the legs going 1 cm up into the top, whose upper
    // face is at 0.76 m and lower face at 0.72 m. Where a leg goes into the top, both are
    // inside: above the top's lower face, below the leg's upper face, or both.
    void theTableIsASolidWithADistance() {
        auto table = test::create<Collider>(test::plugins(), "mesh");
        table->params().set("file", test::scenePath("meshes/table.obj"));
        Cloth cloth;
        table->attach(cloth);
        QCOMPARE(table->signedDistance(Vec3(0, 1, 0)), Real(0.24));
        QVERIFY(std::abs(table->signedDistance(Vec3(0, 0.74f, 0)) + Real(0.02)) < 1e-6f);
        QVERIFY(std::abs(table->signedDistance(Vec3(0.6f, 0.76f, 0)) - Real(0.1)) < 1e-6f);
        for (const Real y : {0.715f, 0.725f, 0.735f, 0.75f})  // in the leg at x = z = -0.42
            QVERIFY(table->signedDistance(Vec3(-0.42f, y, -0.42f)) < 0);
        // 1 mm beside a leg, 5 mm below the top.
        QVERIFY(std::abs(table->signedDistance(Vec3(-0.446f, 0.715f, -0.42f)) - Real(0.001)) <
                1e-5f);
        // Drawn as it is: the area of five boxes, every vertex on the surface.
        const Drawable* drawable = roleOf<Drawable>(*table);
        QVERIFY(drawable);
        const RenderMesh mesh = drawable->renderMesh();
        const double top = 2 * 1.0 * 1.0 + 4 * 1.0 * 0.04;
        const double legs = 4 * (2 * 0.05 * 0.05 + 4 * 0.05 * 0.73);
        QVERIFY(std::abs(test::renderMeshArea(mesh) - (top + legs)) < 1e-4);
        // Every vertex drawn where the surface is, normals outward: a single thin box (the
        // table draws its legs' ends inside its top, off the surface).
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
        test::dropTriangles(simulation);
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
        test::dropTriangles(simulation);
        for (int s = 0; s < 1000; ++s) simulation.step();
        QVERIFY(std::abs(simulation.cloth().x[0].y() - Real(0.005)) < 1e-5f);

        Scene below = particleScene(dir_.path(), "[0, -0.1, 0]", 1.0 / 60,
                                    "  - {type: mesh, file: triangle.obj}\n", false);
        Simulation up(below);
        test::dropTriangles(up);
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
        test::dropTriangles(mesh);
        test::dropTriangles(plane);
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

    // Parts that overlap or share a face, as a modeller builds a solid: a beam 0.5 m square
    // going 0.2 m into the side of a 1 m cube, and two 1 m cubes side by side sharing a face
    // (welded into one mesh). Inside is the union of the boxes: in the overlap, in either box
    // alone, on both sides of the faces buried in the other box; outside, the distance is the
    // distance to the union. Points picked by hand near the buried faces, then 4000 random
    // ones (those within 0.1 mm of a face's plane left out).
    void overlappingPartsMakeOneSolid_data() {
        QTest::addColumn<int>("layout");
        QTest::newRow("overlapping") << 0;
        QTest::newRow("sharing a face") << 1;
    }
    void overlappingPartsMakeOneSolid() {
        QFETCH(int, layout);
        const std::vector<test::AlignedBox> boxes = partsLayout(layout);
        write(dir_.filePath("parts.obj"), boxesObj(boxes));
        auto parts = test::create<Collider>(test::plugins(), "mesh");
        parts->params().set("file", dir_.filePath("parts.obj").toStdString());
        Cloth cloth;
        parts->attach(cloth);
        std::vector<Vec3d> points = {{0.5, 0.5, 0.5},   {0.9, 0.5, 0.5},     {1.5, 0.5, 0.5},
                                     {0.79, 0.5, 0.5},  {0.81, 0.5, 0.5},    {0.999, 0.5, 0.5},
                                     {1.001, 0.5, 0.5}, {1.001, 0.76, 0.5},  {0.9, 0.76, 0.5},
                                     {1.5, 0.76, 0.5},  {0.5, 1.001, 0.5},   {1.801, 0.5, 0.5},
                                     {1.0, 1.001, 0.5}, {1.0, 0.999, 0.999}, {1.0, 0.5, 1.001},
                                     {2.001, 0.5, 0.5}, {1.0, 0.74, 0.5},    {1.01, 0.26, 0.26},
                                     {-0.01, 0.5, 0.5}};
        std::mt19937 random(7);
        std::uniform_real_distribution<double> x(-0.2, 2.2), yz(-0.2, 1.2);
        while (points.size() < 4019) {
            const Vec3d p(x(random), yz(random), yz(random));
            if (nearestPlane(boxes, p) > 1e-4) points.push_back(p);
        }
        int wrong = 0;
        for (const Vec3d& p : points) {
            const double truth = unionDistance(boxes, p);
            if (std::abs(truth) < 1e-9) continue;  // on a face
            const double measured = double(parts->signedDistance(p.cast<Real>()));
            const bool right =
                truth < 0 ? measured < 0 : measured >= 0 && std::abs(measured - truth) < 1e-5;
            if (!right && ++wrong <= 5)
                qWarning("at (%g, %g, %g): %g m, expected %s", p.x(), p.y(), p.z(), measured,
                         truth < 0 ? "inside" : std::to_string(truth).c_str());
        }
        QCOMPARE(wrong, 0);
    }

    // A particle inside such a solid, next to a face buried in the other part or in the
    // overlap, is put out of the union of the boxes, `thickness` from its surface, in one step.
    void aParticleInsideOverlappingPartsIsPutOut_data() {
        QTest::addColumn<int>("layout");
        QTest::addColumn<double>("x");  // where the particle starts, at y = z = 0.5
        QTest::newRow("beside the beam's buried end") << 0 << 0.79;
        QTest::newRow("in the overlap") << 0 << 0.9;
        QTest::newRow("past the cube's buried face") << 0 << 1.01;
        QTest::newRow("beside the shared face") << 1 << 1.004;
    }
    void aParticleInsideOverlappingPartsIsPutOut() {
        QFETCH(int, layout);
        QFETCH(double, x);
        const Vec3d start(x, 0.5, 0.5);
        const std::vector<test::AlignedBox> boxes = partsLayout(layout);
        write(dir_.filePath("parts.obj"), boxesObj(boxes));
        const std::string origin = "[" + std::to_string(start.x()) + ", " +
                                   std::to_string(start.y()) + ", " + std::to_string(start.z()) +
                                   "]";
        Scene scene =
            particleScene(dir_.path(), origin, 1e-3, "  - {type: mesh, file: parts.obj}\n", false);
        Simulation simulation(scene);
        test::dropTriangles(simulation);
        simulation.step();
        const Vec3d end = simulation.cloth().x[0].cast<double>();
        qInfo("put at (%.4f, %.4f, %.4f)", end.x(), end.y(), end.z());
        QVERIFY(std::abs(unionDistance(boxes, end) - 0.005) < 1e-5);
    }

    // A cloth of 4 cm triangles draped over a box, a sheet's border and the tutorial's box:
    // where it bends over an edge, a triangle spanning the edge would cut the corner between
    // its vertices, which contact keeps 5 mm from the surface. After every step no point of
    // the solid (its edges and corners above all) is nearer to any cloth triangle than the
    // thickness less 1 mm, by the exact gap between the box and each triangle (BoxGap.h).
    void aDrapedClothKeepsTheThicknessFromEdgesAndCorners_data() {
        QTest::addColumn<QString>("collider");
        QTest::addColumn<double>("bottom");  // of the box; 0 for the sheet
        QTest::newRow("closed box") << "{type: mesh, file: box.obj, mu: 0.5}" << -0.3;
        QTest::newRow("open sheet") << "{type: mesh, file: sheet.obj, mu: 0.5}" << 0.0;
        QTest::newRow("tutorial box")
            << "{type: box, center: [0, -0.15, 0], half_extents: [0.25, 0.15, 0.25], mu: 0.5}"
            << -0.3;
    }
    void aDrapedClothKeepsTheThicknessFromEdgesAndCorners() {
        QFETCH(QString, collider);
        QFETCH(double, bottom);
        write(dir_.filePath("box.obj"), boxObj(Vec3d(-0.25, -0.3, -0.25), Vec3d(0.25, 0, 0.25)));
        write(dir_.filePath("sheet.obj"),
              "v -0.25 0 -0.25\nv 0.25 0 -0.25\nv 0.25 0 0.25\nv -0.25 0 0.25\nf 1 4 3 2\n");
        const std::string text =
            "weft: 1\n"
            "cloth:\n"
            "  grid: {rows: 21, cols: 21, width: 0.8, height: 0.8, origin: [-0.4, 0.02, -0.4], "
            "plane: xz}\n"
            "  mass: 0.2\n"
            "  springs:\n"
            "    structural: {stiffness: 100000, damping: 0.05}\n"
            "    shear: {stiffness: 500, damping: 0.05}\n"
            "    bend: {stiffness: 5, damping: 0.01}\n"
            "integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 1.0}\n"
            "forces: [{type: springs}, {type: gravity}]\n"
            "colliders:\n"
            "  - " +
            collider.toStdString() + "\n";
        Scene scene =
            parseScene(text, (dir_.path() + "/drape.yaml").toStdString(), test::plugins());
        Simulation simulation(scene);
        const std::vector<test::AlignedBox> solid = {
            {Vec3d(-0.25, bottom, -0.25), Vec3d(0.25, 0, 0.25)}};
        double least = std::numeric_limits<double>::infinity();
        long at = -1;
        for (long s = 0; s < 150; ++s) {
            simulation.step();
            const double gap = test::clothGap(simulation.cloth(), solid);
            if (gap < least) {
                least = gap;
                at = s;
            }
        }
        // It lies over the edges, not beside them: the middle on the top, the rim below it.
        const Cloth& cloth = simulation.cloth();
        const Real middle = cloth.x[10 * 21 + 10].y(), rim = cloth.x[10 * 21].y();
        qInfo("least gap %.5f m (step %ld); middle at y = %.4f m, rim at %.4f m", least, at,
              double(middle), double(rim));
        QVERIFY(std::abs(middle - 0.005f) < 1e-4f);
        QVERIFY(rim < -0.1f);
        QVERIFY(least >= 0.005 - 0.001);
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
