// The self_collision plugin: a vertex thrown through a triangle in one substep, and an edge
// swept across another, are stopped on their side; a vertex within the thickness of a face is
// pushed out to the thickness with momentum conserved; two stacked sheets dropped on the
// ground stay a thickness apart; a sheet folding over a ball never passes through itself, on
// 1 and 2 threads alike, bit for bit; triangles removed (tearing) leave the collision test;
// and a thickness that is not positive is refused. Intersections are counted by the
// framework's exact triangle-triangle test (TriangleIntersections.h), independent of the
// plugin's own geometry.

#include "CreateComponent.h"
#include "TestSupport.h"

#include <weft/Collider.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/TriangleIntersections.h>

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using namespace weft;
using test::create;

namespace {

constexpr double kThickness = 0.004;

// Pairs of the cloth's triangles that share no vertex and meet: the framework's exact
// test, independent of the plugin's geometry.
int intersectingPairs(const Cloth& cloth) { return int(countIntersectingTrianglePairs(cloth)); }

// Distance from p to triangle (a, b, c), by the regions of the triangle's plane.
double pointTriangleDistance(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const Vec3d n = (b - a).cross(c - a).normalized();
    const Vec3d q = p - n.dot(p - a) * n;  // the projection onto the plane
    const bool inside = n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 &&
                        n.dot((a - c).cross(q - c)) >= 0;
    if (inside) return std::abs(n.dot(p - a));
    const auto segment = [&](const Vec3d& u, const Vec3d& v) {
        const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
        return (p - (u + t * (v - u))).norm();
    };
    return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

// A horizontal square sheet of n x n vertices as OBJ text, turned by `degrees` about +y,
// its vertices numbered from `first` (1-based).
std::string sheetObj(int n, double size, double height, double degrees, int first) {
    std::string out;
    const double angle = degrees * 3.14159265358979 / 180;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double u = size * (double(c) / (n - 1) - 0.5);
            const double w = size * (double(r) / (n - 1) - 0.5);
            out += "v " + std::to_string(u * std::cos(angle) - w * std::sin(angle)) + " " +
                   std::to_string(height) + " " +
                   std::to_string(u * std::sin(angle) + w * std::cos(angle)) + "\n";
        }
    const auto at = [&](int r, int c) { return std::to_string(first + r * n + c); };
    for (int r = 0; r + 1 < n; ++r)
        for (int c = 0; c + 1 < n; ++c) {
            out += "f " + at(r, c) + " " + at(r + 1, c) + " " + at(r + 1, c + 1) + "\n";
            out += "f " + at(r, c) + " " + at(r + 1, c + 1) + " " + at(r, c + 1) + "\n";
        }
    return out;
}

const char* kSprings =
    "  springs:\n"
    "    structural: {stiffness: 20000, damping: 0.05}\n"
    "    shear: {stiffness: 200, damping: 0.05}\n"
    "    bend: {stiffness: 5, damping: 0.01}\n"
    "integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 1.0}\n"
    "forces:\n"
    "  - {type: springs}\n"
    "  - {type: gravity}\n";

// A square sheet of n x n vertices, `size` wide, dropped from 0.5 m onto a ball on the
// ground, so that its sides fall past the ball and fold onto each other.
std::string foldingScene(int n, double size) {
    return "weft: 1\ncloth:\n  grid: {rows: " + std::to_string(n) + ", cols: " + std::to_string(n) +
           ", width: " + std::to_string(size) + ", height: " + std::to_string(size) +
           ", origin: [" + std::to_string(-size / 2) + ", 0.5, " + std::to_string(-size / 2) +
           "], plane: xz}\n  mass: 0.3\n" + kSprings +
           "colliders:\n"
           "  - {type: sphere, center: [0, 0.15, 0], radius: 0.15, response: contact, mu: 0.4}\n"
           "  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], response: contact, mu: 0.6}\n"
           "  - {type: self_collision}\n";
}

Scene sceneFrom(const std::string& yaml, const std::string& file = "test.yaml") {
    try {
        return parseScene(yaml, file, test::plugins());
    } catch (const SceneError& e) {
        qFatal("%s", e.what());
    }
}

// A cloth of two triangles: A = (0, 1, 2) in the plane y = 0 around the origin, and
// B = (3, 4, 5) whose vertex 3 is just above A's middle and whose others are 0.5 m above A.
Cloth vertexOverTriangle(Real height) {
    Cloth cloth;
    cloth.addParticle(Vec3(-1, 0, -1), 1);
    cloth.addParticle(Vec3(0, 0, 1), 1);
    cloth.addParticle(Vec3(1, 0, -1), 1);
    cloth.addParticle(Vec3(0, height, 0), 1);
    cloth.addParticle(Vec3(0.5f, 0.5f, 0), 1);
    cloth.addParticle(Vec3(0.5f, 0.5f, 0.5f), 1);
    cloth.triangles.add(0, 1, 2);
    cloth.triangles.add(3, 4, 5);
    return cloth;
}

// One call of the collider after the particles moved from `start` to cloth.x in dt.
void resolveAfterMotion(Collider& collider, Cloth& cloth, const std::vector<Vec3>& start, Real dt) {
    StepContext context;
    context.dt = dt;
    context.startPositions = start;
    collider.resolve(context, cloth);
}

// sum m x: a correction that conserves momentum leaves it unchanged.
Vec3d massMoment(const Cloth& cloth) {
    Vec3d sum = Vec3d::Zero();
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        sum += double(cloth.mass[p]) * cloth.x[p].cast<double>();
    return sum;
}

}  // namespace

class TestSelfCollision : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        const std::string origin = test::plugins().originOf("self_collision");
        QVERIFY2(origin.ends_with("weft_self_collision.so"), origin.c_str());
    }

    void defaults() {
        auto collider = create<Collider>("self_collision");
        QCOMPARE(collider->params().getReal("thickness"), kThickness);
        QCOMPARE(collider->params().getReal("mu"), 0.2);
        for (const Parameter& p : collider->params().all()) {
            QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
            QVERIFY2(!p.spec.group.empty(), p.spec.name.c_str());
        }
        QVERIFY_EXCEPTION_THROWN(collider->params().set("mu", -0.1), ParameterError);
        QVERIFY_EXCEPTION_THROWN(collider->params().set("thickness", -0.1), ParameterError);
        // Found by the monkey (editor.render_monkey): 0.5 m on the pile scene took minutes a
        // step, the editor waiting on it.
        QVERIFY_EXCEPTION_THROWN(collider->params().set("thickness", 0.5), ParameterError);
        // No solid: nothing is ever inside it.
        QVERIFY(collider->signedDistance(Vec3::Zero()) > 0);
    }

    void thicknessMustBePositive() {
        auto collider = create<Collider>("self_collision");
        collider->params().set("thickness", 0.0);
        Cloth cloth = vertexOverTriangle(0.01f);
        try {
            collider->attach(cloth);
            QFAIL("a thickness of 0 was accepted");
        } catch (const ParameterError& error) {
            QCOMPARE(error.parameter(), std::string("thickness"));
        }
        // Through a scene, the error names the component.
        Scene scene = sceneFrom(foldingScene(4, 0.3));
        scene.colliders.back()->params().set("thickness", 0.0);
        try {
            Simulation simulation(scene);
            QFAIL("a scene with thickness 0 was accepted");
        } catch (const ParameterError& error) {
            QVERIFY2(QString(error.what()).startsWith("self_collision.thickness"), error.what());
        }
    }

    // Vertex 3 falls 0.21 m in one substep, from 1 cm above triangle A to 20 cm below it:
    // the continuous test stops it above A, clear of it, whether A is free or pinned. The
    // correction moves the centre of mass not at all when A is free (equal masses), moves
    // nothing of A when it is pinned, and every velocity changes by the position change / dt.
    void vertexThrownThroughTriangleIsStopped() {
        for (const bool pinned : {false, true}) {
            auto collider = create<Collider>("self_collision");
            Cloth cloth = vertexOverTriangle(0.01f);
            if (pinned)
                for (Index p : {0, 1, 2}) cloth.pin(p);
            collider->attach(cloth);
            const Real dt = 0.01f;
            const std::vector<Vec3> start = cloth.x;
            cloth.x[3] = Vec3(0, -0.2f, 0);
            cloth.v[3] = (cloth.x[3] - start[3]) / dt;
            QCOMPARE(intersectingPairs(cloth), 1);  // the motion alone would cross
            const Cloth moved = cloth;
            const Vec3d moment = massMoment(cloth);
            resolveAfterMotion(*collider, cloth, start, dt);

            const Vec3d a = cloth.x[0].cast<double>(), b = cloth.x[1].cast<double>(),
                        c = cloth.x[2].cast<double>();
            const Vec3d up =
                (b - a).cross(c - a).normalized() * ((b - a).cross(c - a).y() > 0 ? 1 : -1);
            const double height = up.dot(cloth.x[3].cast<double>() - a);
            QVERIFY2(height > 0.25 * kThickness, qPrintable(QString::number(height)));
            QCOMPARE(intersectingPairs(cloth), 0);
            for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
                const Vec3 expected = moved.v[p] + (cloth.x[p] - moved.x[p]) / dt;
                QVERIFY((cloth.v[p] - expected).norm() < 1e-3f);
            }
            if (pinned) {
                for (Index p : {0, 1, 2}) QCOMPARE(cloth.x[p], start[p]);
            } else {
                QVERIFY2((massMoment(cloth) - moment).norm() < 1e-5,
                         qPrintable(QString::number((massMoment(cloth) - moment).norm())));
            }
        }
    }

    // A cloth squashed to a point (what out-of-range parameters did in the editor's random
    // test) puts every primitive within the thickness of every other: the step fails with
    // the reason at once rather than testing millions of pairs for minutes. The same sheet
    // flat is no such cloth.
    void aCollapsedClothIsRefused() {
        Cloth flat;
        constexpr int n = 24;
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c) flat.addParticle(Vec3(Real(c) / n, 0, Real(r) / n), 1);
        for (int r = 0; r + 1 < n; ++r)
            for (int c = 0; c + 1 < n; ++c) {
                const Index a = r * n + c, b = a + 1, d = a + n, e = a + n + 1;
                flat.triangles.add(a, d, e);
                flat.triangles.add(a, e, b);
            }
        {
            auto collider = create<Collider>("self_collision");
            Cloth cloth = flat;
            collider->attach(cloth);
            const std::vector<Vec3> start = cloth.x;
            resolveAfterMotion(*collider, cloth, start, 0.01f);  // nothing to do, no throw
        }
        auto collider = create<Collider>("self_collision");
        Cloth cloth = flat;
        collider->attach(cloth);
        for (std::size_t p = 0; p < cloth.particleCount(); ++p)
            cloth.x[p] = Vec3(1e-9f * Real(p % 7), 1e-9f * Real(p % 5), 1e-9f * Real(p % 3));
        const std::vector<Vec3> start = cloth.x;
        try {
            resolveAfterMotion(*collider, cloth, start, 0.01f);
            QFAIL("a cloth squashed to a point was resolved");
        } catch (const std::exception& error) {
            QVERIFY2(QString(error.what()).startsWith("the cloth has collapsed onto itself: "),
                     error.what());
        }
    }

    // Two fins: A = (0, 1, 2) hangs below the edge 0-1 along z, in the plane x = 0;
    // B = (3, 4, 5) stands above the edge 3-4 along x, in the plane z = 0. B drops 0.2 m in
    // one substep, so that its edge 3-4 passes through A's edge 0-1 and ends inside A; no
    // vertex meets a face on the way, so only the edge-edge test can see it.
    void edgeSweptThroughEdgeIsCaught() {
        auto collider = create<Collider>("self_collision");
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, -1), 1);
        cloth.addParticle(Vec3(0, 0, 1), 1);
        cloth.addParticle(Vec3(0, -1, 0), 1);
        cloth.addParticle(Vec3(-1, 0.01f, 0), 1);
        cloth.addParticle(Vec3(1, 0.01f, 0), 1);
        cloth.addParticle(Vec3(0, 1, 0), 1);
        cloth.triangles.add(0, 1, 2);
        cloth.triangles.add(3, 4, 5);
        collider->attach(cloth);
        const Real dt = 0.01f;
        const std::vector<Vec3> start = cloth.x;
        for (Index p : {3, 4, 5}) {
            cloth.x[p].y() -= 0.2f;
            cloth.v[p] = (cloth.x[p] - start[p]) / dt;
        }
        QCOMPARE(intersectingPairs(cloth), 1);
        resolveAfterMotion(*collider, cloth, start, dt);
        QCOMPARE(intersectingPairs(cloth), 0);
        // B's edge stays above A's: the middle of 3-4 above the middle of 0-1.
        QVERIFY(0.5f * (cloth.x[3].y() + cloth.x[4].y()) >
                0.5f * (cloth.x[0].y() + cloth.x[1].y()));
    }

    // The fail-safe: vertex 6 lies between two pinned triangles that the pins sweep through
    // each other across it in one substep, A (0, 1, 2) from 1 cm below to 5 cm above, B
    // (3, 4, 5) from 1 cm above to 5 cm below. No position of the vertex is above A and below
    // B at the end, so the continuous passes cannot separate it from both; it goes back to
    // where the substep started it, and its velocity follows (the pins move nothing else).
    void failSafePutsBackWhatCannotBeSeparated() {
        auto collider = create<Collider>("self_collision");
        Cloth cloth;
        for (const Real y : {-0.01f, 0.01f}) {
            cloth.addParticle(Vec3(-1, y, -1), 1);
            cloth.addParticle(Vec3(0, y, 1), 1);
            cloth.addParticle(Vec3(1, y, -1), 1);
        }
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(3, 0, 0), 1);
        cloth.addParticle(Vec3(3, 0, 1), 1);
        cloth.triangles.add(0, 1, 2);
        cloth.triangles.add(3, 4, 5);
        cloth.triangles.add(6, 7, 8);
        for (Index p = 0; p < 6; ++p) cloth.pin(p);
        collider->attach(cloth);
        const Real dt = 0.01f;
        const std::vector<Vec3> start = cloth.x;
        for (Index p = 0; p < 3; ++p) cloth.x[p].y() += 0.06f;
        for (Index p = 3; p < 6; ++p) cloth.x[p].y() -= 0.06f;
        cloth.x[6] = Vec3(0.01f, -0.001f, 0.01f);  // the integrator's small move
        cloth.v[6] = (cloth.x[6] - start[6]) / dt;
        const std::vector<Vec3> pinned(cloth.x.begin(), cloth.x.begin() + 6);
        resolveAfterMotion(*collider, cloth, start, dt);
        QCOMPARE(cloth.x[6], start[6]);
        QVERIFY(cloth.v[6].norm() < 1e-5f);
        for (Index p = 0; p < 6; ++p) QCOMPARE(cloth.x[p], pinned[p]);
    }

    // Without start positions (no Simulation), only the proximity stage runs: vertex 3, 1 mm
    // above A's middle, goes to the thickness from A's plane, and A gives way in proportion
    // (equal masses: the centre of mass stays).
    void proximityPushesToTheThickness() {
        auto collider = create<Collider>("self_collision");
        collider->params().set("mu", 0.0);
        Cloth cloth = vertexOverTriangle(0.001f);
        collider->attach(cloth);
        const Vec3d moment = massMoment(cloth);
        StepContext context;
        context.dt = 0.01f;
        collider->resolve(context, cloth);
        const Vec3d a = cloth.x[0].cast<double>(), b = cloth.x[1].cast<double>(),
                    c = cloth.x[2].cast<double>();
        const double distance = pointTriangleDistance(cloth.x[3].cast<double>(), a, b, c);
        QVERIFY2(std::abs(distance - kThickness) < 1e-6, qPrintable(QString::number(distance)));
        QVERIFY(cloth.x[0].y() < 0);  // A moved away from the vertex
        QVERIFY((massMoment(cloth) - moment).norm() < 1e-6);
        // Velocities follow: 3 mm in 10 ms at most.
        QVERIFY(cloth.v[3].y() > 0 && cloth.v[3].y() < 0.3f + 1e-4f);
    }

    // Two 12 x 12 sheets, 0.5 m wide, 2 cm apart and turned 10 degrees from each other, fall
    // onto the ground: at every step no triangle of one passes through the other and no
    // particle is more than 1 mm inside the ground's thickness (the upper sheet landing on
    // the lower one must not push it into the ground), and at the end every vertex of the
    // upper sheet lies at least about the thickness from every triangle of the lower one.
    // Listed before the ground, the self-collision still runs after it.
    void stackedSheetsStayApart_data() {
        QTest::addColumn<bool>("listedFirst");
        QTest::newRow("self_collision last") << false;
        QTest::newRow("self_collision first") << true;
    }
    void stackedSheetsStayApart() {
        QFETCH(bool, listedFirst);
        const std::string ground =
            "  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], response: contact, mu: 0.6}\n";
        const std::string self = "  - {type: self_collision}\n";
        QTemporaryDir folder;
        QVERIFY(folder.isValid());
        const int n = 12;
        {
            std::ofstream obj(folder.filePath("two_sheets.obj").toStdString());
            obj << sheetObj(n, 0.5, 0.1, 0, 1) << sheetObj(n, 0.5, 0.12, 10, n * n + 1);
        }
        Scene scene =
            sceneFrom(std::string("weft: 1\ncloth:\n  mesh: two_sheets.obj\n"
                                  "  mass: 0.2\n") +
                          kSprings + "colliders:\n" + (listedFirst ? self + ground : ground + self),
                      folder.filePath("stack.yaml").toStdString());
        Simulation simulation(scene);
        const Cloth& cloth = simulation.cloth();
        QCOMPARE(int(cloth.particleCount()), 2 * n * n);
        const Real groundThickness = 0.005f;  // the plane's default
        for (int s = 0; s < 60; ++s) {
            simulation.step();
            QCOMPARE(intersectingPairs(cloth), 0);
            Real lowest = 1;
            for (const Vec3& x : cloth.x) lowest = std::min(lowest, x.y());
            QVERIFY2(lowest > groundThickness - 1e-3f,
                     qPrintable(QString("step %1: a particle at %2 m").arg(s).arg(lowest)));
        }
        const auto lowerOf = [&](Index p) { return p < n * n; };
        double nearest = 1e9;
        for (Index p = n * n; p < 2 * n * n; ++p)
            for (const auto& t : cloth.triangles.v) {
                if (!lowerOf(t[0])) continue;
                nearest = std::min(nearest, pointTriangleDistance(cloth.x[p].cast<double>(),
                                                                  cloth.x[t[0]].cast<double>(),
                                                                  cloth.x[t[1]].cast<double>(),
                                                                  cloth.x[t[2]].cast<double>()));
            }
        QVERIFY2(nearest > 0.75 * kThickness && nearest < 3 * kThickness,
                 qPrintable(QString::number(nearest)));
        // Both lie on the ground, the upper one on the lower.
        for (Index p = 0; p < 2 * n * n; ++p) QVERIFY(cloth.x[p].y() < 0.02f);
    }

    // A 32 x 32 sheet, 1 m wide, falls over a ball of radius 0.15 m and folds onto itself
    // on the ground: without self-collision its folds pass through each other; with it, no
    // two triangles that share no vertex ever meet, and 1, 2 and 3 threads give the same
    // positions to the bit (32 x 32 is large enough for the parallel searches to split).
    void foldingSheetNeverPassesThroughItself() {
        const int steps = 75;
        const auto run = [&](int threads, bool enabled, int& worst) {
            Scene scene = sceneFrom(foldingScene(32, 1.0));
            scene.colliders.back()->setEnabled(enabled);
            Simulation simulation(scene);
            simulation.setThreads(threads);
            worst = 0;
            for (int s = 0; s < steps; ++s) {
                simulation.step();
                worst = std::max(worst, intersectingPairs(simulation.cloth()));
            }
            return simulation.cloth().x;
        };
        int worst = 0;
        run(1, false, worst);
        QVERIFY2(worst > 0, "the scene does not fold through itself without self_collision");
        const std::vector<Vec3> one = run(1, true, worst);
        QCOMPARE(worst, 0);
        for (int threads : {2, 3}) {
            const std::vector<Vec3> other = run(threads, true, worst);
            QCOMPARE(worst, 0);
            QCOMPARE(one.size(), other.size());
            QVERIFY2(std::memcmp(one.data(), other.data(), one.size() * sizeof(Vec3)) == 0,
                     qPrintable(QString("%1 threads").arg(threads)));
        }
    }

    // The pile scene (scenes/pile.yaml, 48 x 48) for its first second (PILE_STEPS steps if
    // set): no two triangles that share no vertex meet after any step, on 1 thread or 2, and
    // both give the same positions to the bit.
    void pileSceneNeverPassesThroughItself() {
        const int steps = qEnvironmentVariableIntValue("PILE_STEPS") > 0
                              ? qEnvironmentVariableIntValue("PILE_STEPS")
                              : 60;
        std::vector<Vec3> positions[2];
        for (int threads : {1, 2}) {
            Scene scene = loadScene(test::scenePath("pile.yaml"), test::plugins());
            Simulation simulation(scene);
            simulation.setThreads(threads);
            for (int s = 0; s < steps; ++s) {
                simulation.step();
                QCOMPARE(intersectingPairs(simulation.cloth()), 0);
            }
            positions[threads - 1] = simulation.cloth().x;
        }
        QVERIFY(std::memcmp(positions[0].data(), positions[1].data(),
                            positions[0].size() * sizeof(Vec3)) == 0);
    }

    // Triangles removed between calls (tearing swaps the last into the hole) leave the test:
    // with A removed, the vertex falls through where A was; with A replaced by a triangle far
    // away (the same count of triangles), too.
    void removedTrianglesNoLongerCollide() {
        for (const bool replace : {false, true}) {
            auto collider = create<Collider>("self_collision");
            Cloth cloth = vertexOverTriangle(0.01f);
            if (replace) {
                cloth.addParticle(Vec3(5, 0, 5), 1);
                cloth.addParticle(Vec3(6, 0, 5), 1);
                cloth.addParticle(Vec3(5, 0, 6), 1);
            }
            collider->attach(cloth);
            const Real dt = 0.01f;
            resolveAfterMotion(*collider, cloth, cloth.x, dt);  // the mesh with A, cached
            cloth.triangles.remove(0);
            if (replace) cloth.triangles.add(6, 7, 8);
            const std::vector<Vec3> start = cloth.x;
            cloth.x[3] = Vec3(0, -0.2f, 0);
            resolveAfterMotion(*collider, cloth, start, dt);
            QCOMPARE(cloth.x[3], Vec3(0, -0.2f, 0));
        }
        // And in a folding sheet that loses a third of its triangles at 0.4 s: no meeting
        // triangles before or after, and no stale index (the suite runs under sanitizers).
        Scene scene = sceneFrom(foldingScene(20, 0.8));
        Simulation simulation(scene);
        for (int s = 0; s < 60; ++s) {
            if (s == 24)
                for (std::size_t t = 0; t < simulation.cloth().triangles.size(); t += 2)
                    simulation.cloth().triangles.remove(t);
            simulation.step();
            QCOMPARE(intersectingPairs(simulation.cloth()), 0);
        }
    }
};

QTEST_GUILESS_MAIN(TestSelfCollision)
#include "test_self_collision.moc"
