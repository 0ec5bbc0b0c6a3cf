// Scene tracks: a real or vec3 parameter keyframed over simulated time, linear between keys,
// set by the Simulation at the end time of every substep; loaded, checked and saved with the
// scene.

#include "BuiltinType.h"
#include "TestSupport.h"

#include <weft/Registry.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <memory>
#include <string>
#include <vector>

using namespace weft;

namespace {

// Records the value of its `height` parameter each time it resolves, with the substep's end.
class ProbeCollider : public Collider {
public:
    ProbeCollider() { params().real("height", height, 0.0).help("Probed."); }
    void resolve(const StepContext& context, Cloth&) override {
        seen.push_back({context.time + double(context.dt), height});
    }
    Real signedDistance(const Vec3&) const override { return 1; }

    double height = 0;
    std::vector<std::pair<double, double>> seen;  // (substep end time, height)
};

Registry& registry() {
    static const std::unique_ptr<Registry> instance = [] {
        auto r = test::standardRegistry();
        test::addBuiltinType<ProbeCollider>(*r, "probe", "tracks test");
        return r;
    }();
    return *instance;
}

Scene sceneWith(const std::string& tracks) {
    return parseScene("weft: 1\ncloth:\n  grid: {rows: 2, cols: 2}\n"
                      "integrator: {type: semi_implicit_euler, dt: 0.1, substeps: 4}\n"
                      "colliders:\n  - {type: probe}\n  - {type: sphere, name: ball}\n"
                      "tracks:\n" +
                          tracks,
                      "tracks.yaml", registry());
}

}  // namespace

class TracksTest : public QObject {
    Q_OBJECT

private slots:
    void valuesAreLinearBetweenKeysAndHeldOutside() {
        SceneTrack track;
        track.keys = {{1.0, 2.0}, {3.0, 6.0}, {4.0, 0.0}};
        QCOMPARE(std::get<double>(track.valueAt(0.0)), 2.0);
        QCOMPARE(std::get<double>(track.valueAt(1.0)), 2.0);
        QCOMPARE(std::get<double>(track.valueAt(2.5)), 5.0);
        QCOMPARE(std::get<double>(track.valueAt(3.0)), 6.0);
        QCOMPARE(std::get<double>(track.valueAt(3.25)), 4.5);
        QCOMPARE(std::get<double>(track.valueAt(9.0)), 0.0);

        SceneTrack moving;
        moving.keys = {{0.0, Vec3d(0, 0, 0)}, {2.0, Vec3d(0, 0.5, 1)}};
        QVERIFY(std::get<Vec3d>(moving.valueAt(1.0)).isApprox(Vec3d(0, 0.25, 0.5)));
    }

    void theSimulationSetsTheValueAtEverySubstepsEnd() {
        Scene scene = sceneWith("  - {param: probe.height, keys: [[0, 0], [1, 10]]}\n");
        auto* probe = dynamic_cast<ProbeCollider*>(scene.find("probe"));
        QVERIFY(probe);
        Simulation simulation(scene);
        QCOMPARE(probe->height, 0.0);  // the value at time 0 before the first step
        for (int s = 0; s < 3; ++s) simulation.step();
        QCOMPARE(probe->seen.size(), std::size_t(12));
        for (const auto& [end, height] : probe->seen) QVERIFY(std::abs(height - 10 * end) < 1e-6);  // end: time + float dt
        simulation.reset();
        QCOMPARE(probe->height, 0.0);
    }

    void aTrackedPoseIsAParameterLikeAnyOther() {
        Scene scene =
            sceneWith("  - {param: ball.center, keys: [[0, [0, -3, 0]], [1, [1, -3, 0]]]}\n");
        QVERIFY(scene.isTracked("ball", "center"));
        QVERIFY(!scene.isTracked("ball", "radius"));
        Simulation simulation(scene);
        for (int s = 0; s < 5; ++s) simulation.step();
        QVERIFY(scene.find("ball")->params().getVec3("center").isApprox(Vec3d(0.5, -3, 0)));
    }

    void tracksAreSavedAndLoadedBack() {
        const Scene scene = sceneWith("  - {param: probe.height, keys: [[0, 1.5], [2.25, -4]]}\n"
                                      "  - {param: ball.center, keys: [[0.5, [1, 2, 3]]]}\n");
        const Scene again = parseScene(sceneToYaml(scene), "again.yaml", registry());
        QCOMPARE(again.tracks.size(), std::size_t(2));
        for (std::size_t t = 0; t < 2; ++t) {
            QCOMPARE(again.tracks[t].component, scene.tracks[t].component);
            QCOMPARE(again.tracks[t].parameter, scene.tracks[t].parameter);
            QCOMPARE(again.tracks[t].keys.size(), scene.tracks[t].keys.size());
            for (std::size_t k = 0; k < scene.tracks[t].keys.size(); ++k) {
                QCOMPARE(again.tracks[t].keys[k].time, scene.tracks[t].keys[k].time);
                QVERIFY(again.tracks[t].keys[k].value == scene.tracks[t].keys[k].value);
            }
        }
    }

    void aTrackWhoseComponentIsRemovedIsAProblem() {
        Scene scene = sceneWith("  - {param: ball.radius, keys: [[0, 0.5], [1, 1]]}\n");
        scene.remove(*scene.find("ball"));
        const std::vector<SceneProblem> problems = scene.problems();
        QCOMPARE(problems.size(), std::size_t(1));
        QCOMPARE(problems[0].kind, SceneProblem::Kind::BadTrack);
        QCOMPARE(problems[0].track, std::optional<std::size_t>(0));
        // And the Simulation passes it over rather than failing.
        Simulation simulation(scene);
        simulation.step();
    }
};

QTEST_GUILESS_MAIN(TracksTest)
#include "test_tracks.moc"
