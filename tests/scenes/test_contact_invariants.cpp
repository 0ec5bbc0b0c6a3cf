// Every scene of scenes/, as a user runs it, for 3 s past its last event, on 1 and 2 threads:
// after every step (so in every frame `weft run --export` writes) no two triangles of the
// cloth that share no vertex intersect (the framework's exact triangle test, independent of
// the self-collision code), no particle is more than 1 mm inside a solid's surface offset by
// its thickness (with the contact response), and both thread counts give the same bits. On
// the table, no point of the table (its edges and corners above all) comes nearer to a
// triangle of the cloth than the thickness less 1 mm either, by the exact gap between each of
// its boxes and each triangle (BoxGap.h). A cloth resting on the table or on the ground
// settles to less than 1e-6 J per particle.
//
// WEFT_COLLISION_SCENE_SECONDS shortens the runs (the AddressSanitizer preset).

#include "BoxGap.h"
#include "TestSupport.h"

#include <weft/ClothBuilder.h>
#include <weft/Registry.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>
#include <weft/SurfaceCollider.h>
#include <weft/TriangleIntersections.h>

#include <QDir>
#include <QtTest>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace weft;

namespace {

double secondsToRun(double full) {
    if (const char* text = std::getenv("WEFT_COLLISION_SCENE_SECONDS")) {
        const double seconds = std::strtod(text, nullptr);
        if (seconds > 0) return std::min(seconds, full);
    }
    return full;
}

// Runs the scene for `seconds` on `threads`, checking every step; returns the final cloth.
Cloth runChecked(const std::string& name, int threads, double seconds, bool* ok) {
    *ok = false;
    Scene scene = loadScene(test::scenePath(name), test::plugins());
    Simulation simulation(scene);
    simulation.setThreads(threads);
    std::vector<const SurfaceCollider*> solids;
    for (const auto& c : scene.colliders)
        if (const auto* solid = dynamic_cast<const SurfaceCollider*>(c.get()))
            solids.push_back(solid);
    const long steps = long(seconds / simulation.timeStep() + 0.5);
    for (long s = 0; s < steps; ++s) {
        simulation.step();
        const Cloth& cloth = simulation.cloth();
        const std::size_t pairs = countIntersectingTrianglePairs(cloth);
        if (pairs != 0) {
            qWarning("%s, %d threads, step %ld: %zu intersecting triangle pairs", name.c_str(),
                     threads, s, pairs);
            return cloth;
        }
        if (name == "table.yaml") {
            // The table's five boxes, as its mesh file lists them (the scene does not move it).
            static const std::vector<test::AlignedBox> boxes =
                test::boxesOfMesh(loadMeshGeometry(test::scenePath("meshes/table.obj")));
            const auto table = std::find_if(solids.begin(), solids.end(), [](const auto* solid) {
                return solid->name() == "table";
            });
            const double gap = test::clothGap(cloth, boxes);
            if (table == solids.end() || gap < (*table)->response().thickness - 1e-3) {
                qWarning("%s, %d threads, step %ld: the cloth is %g m from the table", name.c_str(),
                         threads, s, gap);
                return cloth;
            }
        }
        for (const SurfaceCollider* solid : solids) {
            // The report's rule (`stop`) keeps the position at which a particle crossed the
            // plane (DESIGN: "a particle with y <= -10 gets velocity 0"); it stays available
            // under its name, and only the contact response promises a depth.
            if (solid->response().kind == ContactResponse::Kind::Stop) continue;
            const Real floor = Real(solid->response().thickness) - Real(1e-3);
            for (std::size_t p = 0; p < cloth.particleCount(); ++p)
                if (solid->signedDistance(cloth.x[p]) < floor) {
                    qWarning("%s, %d threads, step %ld: particle %zu is %g m from %s", name.c_str(),
                             threads, s, p, double(solid->signedDistance(cloth.x[p])),
                             solid->name().c_str());
                    return cloth;
                }
        }
    }
    *ok = true;
    return simulation.cloth();
}

// Three seconds past the scene's last event (the pins let go, a pin dragged away), so that
// what the event starts is seen through.
double scenarioSeconds(const std::string& name) {
    const Scene scene = loadScene(test::scenePath(name), test::plugins());
    double last = 0;
    for (const SceneEvent& event : scene.events) last = std::max(last, event.at);
    return last + 3.0;
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

}  // namespace

class TestContactInvariants : public QObject {
    Q_OBJECT

private slots:
    void neverIntersectsNorEntersASolid_data() {
        QTest::addColumn<QString>("scene");
        const QDir dir(QString::fromStdString(test::scenePath("")));
        const QStringList files = dir.entryList({"*.yaml"}, QDir::Files, QDir::Name);
        QVERIFY(files.contains("pile.yaml"));
        for (const QString& name : files) QTest::newRow(qPrintable(name)) << name;
    }
    void neverIntersectsNorEntersASolid() {
        QFETCH(QString, scene);
        const double seconds = secondsToRun(scenarioSeconds(scene.toStdString()));
        bool one = false, two = false;
        const Cloth single = runChecked(scene.toStdString(), 1, seconds, &one);
        QVERIFY(one);
        const Cloth dual = runChecked(scene.toStdString(), 2, seconds, &two);
        QVERIFY(two);
        QVERIFY(sameBits(single.x, dual.x));
        QVERIFY(sameBits(single.v, dual.v));
    }

    // Friction holds the cloth still: no jitter left once it has settled.
    void aClothOnASolidComesToRest_data() {
        QTest::addColumn<QString>("scene");
        QTest::newRow("table") << "table.yaml";
        QTest::newRow("ground") << "ground.yaml";
    }
    void aClothOnASolidComesToRest() {
        QFETCH(QString, scene);
        bool ok = false;
        const Cloth cloth = runChecked(scene.toStdString(), 2, secondsToRun(6.0), &ok);
        QVERIFY(ok);
        const double perParticle = measure(cloth).kineticEnergy / double(cloth.particleCount());
        qInfo("kinetic energy %.3g J per particle", perParticle);
        if (secondsToRun(6.0) == 6.0) QVERIFY(perParticle < 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestContactInvariants)
#include "test_contact_invariants.moc"
