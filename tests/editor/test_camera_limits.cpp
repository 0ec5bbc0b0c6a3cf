// The viewport camera's limits: its pitch never goes below kMinPitch however far one drags,
// the eye never goes below a ground while the target is above it (orbit, zoom, pan and
// framing alike), and framing a scene takes the colliders' solids in with the cloth.

#include "CameraFraming.h"
#include "OrbitCamera.h"

#include <QtTest>

#include <random>

using namespace weft;
using namespace weft::editor;

class TestCameraLimits : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void thePitchStaysWithinItsLimits() {
        OrbitCamera camera;
        camera.setAngles(0, 0);
        camera.orbit(0, -10);  // dragging far upwards on the background
        QCOMPARE(camera.pitch(), OrbitCamera::kMinPitch);
        camera.setAngles(1, -3);
        QCOMPARE(camera.pitch(), OrbitCamera::kMinPitch);
        camera.orbit(0, 10);
        QCOMPARE(camera.pitch(), OrbitCamera::kMaxPitch);
    }

    void theEyeStaysAboveTheGround() {
        std::mt19937 random(7);
        std::uniform_real_distribution<float> unit(-1, 1);
        OrbitCamera camera;
        camera.setTarget(Vec3(0, -2, 0));
        camera.setDistance(8);
        camera.setGround(-10.0f);
        for (int k = 0; k < 2000; ++k) {
            switch (k % 4) {
            case 0: camera.orbit(unit(random), 2 * unit(random)); break;
            case 1: camera.zoom(1 + 0.5f * unit(random)); break;
            case 2: camera.pan(200 * unit(random), 200 * unit(random), 600); break;
            default: camera.orbit(0, -5); break;
            }
            QVERIFY(camera.pitch() >= OrbitCamera::kMinPitch);
            QVERIFY(camera.pitch() >= camera.minimumPitch() - 1e-6f);
            if (camera.target().y() > -10)
                QVERIFY2(camera.eye().y() > -10,
                         qPrintable(QString("step %1: eye at %2, target at %3")
                                        .arg(k)
                                        .arg(camera.eye().y())
                                        .arg(camera.target().y())));
        }
        // A target just over the ground, looked at from a little below the horizon: the
        // pitch is raised until the eye is above the ground.
        camera.setTarget(Vec3(0, -9.9f, 0));
        camera.setDistance(20);
        camera.setAngles(0, -0.1f);
        QVERIFY(camera.pitch() > 0);
        QVERIFY(camera.eye().y() > -10);
    }

    void framingASceneTakesItsSolidsIn() {
        // The default scene: a 2 m curtain from y = 0 down, a sphere of 1 m at y = -4 and the
        // ground at y = -10.
        ClothFrame frame;
        for (int r = 0; r < 5; ++r)
            for (int c = 0; c < 5; ++c) frame.positions.emplace_back(-1 + c / 2.0f, -r / 2.0f, 0);
        frame.surfaces.push_back(std::make_shared<RenderMesh>(sphereRenderMesh(Vec3(0, -4, 0.2f),
                                                                               1.0f)));
        frame.surfaces.push_back(
            std::make_shared<RenderMesh>(planeRenderMesh(Vec3(0, -10, 0), Vec3(0, 1, 0), 100.0f)));
        QCOMPARE(groundHeight(frame), std::optional<float>(-10.0f));
        const Bounds bounds = sceneBounds(frame);
        QVERIFY(bounds.min.y() < -4.9f && bounds.max.y() > -0.01f);
        QVERIFY(bounds.min.x() > -1.5f);  // not the ground's 100 m
        OrbitCamera camera;
        camera.orbit(2, -1);
        QVERIFY(frameScene(camera, frame));
        QCOMPARE(camera.yaw(), OrbitCamera::kDefaultYaw);
        QCOMPARE(camera.pitch(), OrbitCamera::kDefaultPitch);
        QVERIFY((camera.target() - bounds.centre()).norm() < 1e-5f);
        QVERIFY(camera.eye().y() > -10);
    }
};

QTEST_GUILESS_MAIN(TestCameraLimits)
#include "test_camera_limits.moc"
