// The viewport's camera and picking as geometry: rays through pixels, the particle under the
// cursor, the drag plane, orbit, pan, zoom and framing. Every expected value is worked out
// by hand from the camera's definition (OrbitCamera.h): yaw 0 and pitch 0 put the eye on
// the target's +z side, the near plane lies at a hundredth of the distance.

#include "OrbitCamera.h"
#include "Picking.h"

#include <QtTest>
#include <algorithm>
#include <cmath>

using namespace weft;
using namespace weft::editor;

namespace {

constexpr float kPi = 3.14159265358979f;

using Vec4f = Eigen::Vector4f;

bool near(const Vec3& a, const Vec3& b, float tolerance = 1e-4f) {
    return (a - b).norm() <= tolerance;
}

QByteArray text(const Vec3& v) {
    return QByteArray::number(v.x()) + ", " + QByteArray::number(v.y()) + ", " +
           QByteArray::number(v.z());
}

// Target at the origin, 5 m away on +z, a 90 degree vertical field of view: at the target's
// depth the view is 10 m high, and the near plane (0.05 m from the eye) is 0.1 m high.
OrbitCamera frontCamera(float aspect) {
    OrbitCamera camera;
    camera.setTarget(Vec3::Zero());
    camera.setDistance(5);
    camera.setAngles(0, 0);
    camera.setFieldOfView(90);
    camera.setAspect(aspect);
    return camera;
}

Vec3 ndcOf(const OrbitCamera& camera, const Vec3& p) {
    const Eigen::Vector4f clip = camera.viewProjection() * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    return clip.head<3>() / clip.w();
}

}  // namespace

class TestPicking : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void theCentreRayRunsAlongTheCameraAxis() {
        const OrbitCamera front = frontCamera(1);
        Ray ray = rayThroughPixel(front.viewProjection(), Vec2(100, 100), Vec2(50, 50));
        QVERIFY2(near(ray.direction, Vec3(0, 0, -1)), text(ray.direction));
        QVERIFY2(near(ray.origin, Vec3(0, 0, 4.95f)), text(ray.origin));

        // Any camera: the forward axis from yaw y and pitch p is
        // -(cos p sin y, sin p, cos p cos y), the near plane 0.01 * 3 m from the eye.
        OrbitCamera camera;
        camera.setTarget(Vec3(1, -2, 0.5f));
        camera.setDistance(3);
        camera.setAngles(0.7f, 0.4f);
        camera.setAspect(1.5f);
        const float y = 0.7f, p = 0.4f;
        const Vec3 forward =
            -Vec3(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
        const Vec3 eye = Vec3(1, -2, 0.5f) - 3 * forward;
        ray = rayThroughPixel(camera.viewProjection(), Vec2(300, 200), Vec2(150, 100));
        QVERIFY2(near(ray.direction, forward), text(ray.direction));
        QVERIFY2(near(ray.origin, eye + 0.03f * forward, 1e-3f), text(ray.origin));
        QVERIFY(near(camera.forward(), forward));
        QVERIFY(near(camera.eye(), eye));
    }

    void cornerRaysPassThroughTheNearPlaneCorners() {
        // 200 x 100 pixels, aspect 2: the near plane (z = 4.95) spans x in [-0.1, 0.1] and
        // y in [-0.05, 0.05]. The top-left pixel corner is (-0.1, 0.05), the bottom-right
        // one (0.1, -0.05).
        const OrbitCamera camera = frontCamera(2);
        const Ray topLeft = rayThroughPixel(camera.viewProjection(), Vec2(200, 100), Vec2(0, 0));
        QVERIFY2(near(topLeft.origin, Vec3(-0.1f, 0.05f, 4.95f)), text(topLeft.origin));
        // From the eye (0, 0, 5) towards it: (-0.1, 0.05, -0.05), that is (-2, 1, -1) / sqrt 6.
        QVERIFY2(near(topLeft.direction, Vec3(-2, 1, -1) / std::sqrt(6.0f)),
                 text(topLeft.direction));
        const Ray bottomRight =
            rayThroughPixel(camera.viewProjection(), Vec2(200, 100), Vec2(200, 100));
        QVERIFY2(near(bottomRight.origin, Vec3(0.1f, -0.05f, 4.95f)), text(bottomRight.origin));
        QVERIFY(near(bottomRight.direction, Vec3(2, -1, -1) / std::sqrt(6.0f)));
    }

    void projectionIsThePickingRaysInverse() {
        // At z = 0 the view is 10 m across 100 pixels: 10 pixels per metre from the centre.
        const OrbitCamera camera = frontCamera(1);
        const auto pixel = projectToPixel(camera.viewProjection(), Vec2(100, 100), Vec3(1, -2, 0));
        QVERIFY(pixel);
        QVERIFY(std::abs(pixel->x() - 60) < 1e-3f && std::abs(pixel->y() - 70) < 1e-3f);
        // Behind the eye: no pixel.
        QVERIFY(!projectToPixel(camera.viewProjection(), Vec2(100, 100), Vec3(0, 0, 6)));
    }

    void theNearestParticleWithinTheRadiusIsPicked() {
        const OrbitCamera camera = frontCamera(1);
        const Mat4 vp = camera.viewProjection();
        const Vec2 size(100, 100);
        // At 10 pixels per metre on z = 0: (0,0,0) at pixel (50, 50), (1,0,0) at (60, 50),
        // (0,-2,0) at (50, 70). (2, 0, -5) is twice as far, so x = 2 lands at 60 as well.
        // (0, 0, 10) is behind the eye.
        const std::vector<Vec3> particles{Vec3(2, 0, -5), Vec3(0, 0, 0), Vec3(1, 0, 0),
                                          Vec3(0, -2, 0), Vec3(0, 0, 10)};
        QCOMPARE(nearestParticle(particles, vp, size, Vec2(58, 50), 5), std::optional<Index>(2));
        QCOMPARE(nearestParticle(particles, vp, size, Vec2(50, 69), 3), std::optional<Index>(3));
        // (55, 50) is 5 pixels from both (50, 50) and (60, 50): nothing within 4 pixels.
        QCOMPARE(nearestParticle(particles, vp, size, Vec2(55, 50), 4), std::nullopt);
        QCOMPARE(nearestParticle(particles, vp, size, Vec2(90, 10), 20), std::nullopt);
        // Particle 4 behind the eye would project onto the centre too; it is not picked.
        QCOMPARE(nearestParticle(particles, vp, size, Vec2(50, 50), 5), std::optional<Index>(1));
        // Particles 0 and 2 both project to (60, 50): the one nearer the eye wins.
        QCOMPARE(nearestParticle(particles, vp, size, Vec2(60, 50), 5), std::optional<Index>(2));
    }

    void theDragPlaneFacesTheCameraAndMeetsTheRay() {
        OrbitCamera camera = frontCamera(1);
        Plane plane = dragPlane(Vec3(1, 2, 0), camera.forward());
        QVERIFY(near(plane.normal, Vec3(0, 0, 1)));
        QVERIFY(near(plane.point, Vec3(1, 2, 0)));
        // Pixel (75, 25) is at NDC (0.5, 0.5): the ray leaves the eye (0, 0, 5) along
        // (0.5, 0.5, -1) and meets z = 0 after 5 steps, at (2.5, 2.5, 0).
        Ray ray = rayThroughPixel(camera.viewProjection(), Vec2(100, 100), Vec2(75, 25));
        std::optional<Vec3> hit = intersect(ray, plane);
        QVERIFY(hit);
        QVERIFY2(near(*hit, Vec3(2.5f, 2.5f, 0)), text(*hit));

        // Yaw 90 degrees: the eye at (5, 0, 0) looks along -x, right is -z, up is +y. The
        // plane through (0.5, 0, 0) is x = 0.5; the ray through (75, 25) runs along
        // (-1, 0.5, -0.5) and reaches it after 4.5 steps, at (0.5, 2.25, -2.25).
        camera.setAngles(kPi / 2, 0);
        QVERIFY(near(camera.right(), Vec3(0, 0, -1)));
        plane = dragPlane(Vec3(0.5f, 0, 0), camera.forward());
        QVERIFY(near(plane.normal, Vec3(1, 0, 0)));
        ray = rayThroughPixel(camera.viewProjection(), Vec2(100, 100), Vec2(75, 25));
        hit = intersect(ray, plane);
        QVERIFY(hit);
        QVERIFY2(near(*hit, Vec3(0.5f, 2.25f, -2.25f)), text(*hit));

        // A ray along the plane never meets it; one pointing away meets it behind its origin.
        QVERIFY(!intersect(Ray{Vec3(0, 0, 1), Vec3(1, 0, 0)}, Plane{Vec3::Zero(), Vec3::UnitZ()}));
        QVERIFY(!intersect(Ray{Vec3(0, 0, 1), Vec3(0, 0, 1)}, Plane{Vec3::Zero(), Vec3::UnitZ()}));
    }

    void orbitKeepsTheDistanceToTheTarget() {
        OrbitCamera camera;
        camera.setTarget(Vec3(1, 2, 3));
        camera.setDistance(4);
        camera.setAspect(1.3f);
        const Vec3 before = camera.eye();
        for (int i = 0; i < 50; ++i) {
            camera.orbit(0.37f, i % 2 ? 0.21f : -0.17f);
            // The eye as the view matrix has it: the inverse's translation.
            const Vec3 eye = camera.view().inverse().block<3, 1>(0, 3);
            QVERIFY2(std::abs((eye - Vec3(1, 2, 3)).norm() - 4) < 1e-4f, text(eye));
            // The target stays on the axis, 4 m ahead.
            const Vec4f t = camera.view() * Vec4f(1, 2, 3, 1);
            QVERIFY2(near(t.head<3>(), Vec3(0, 0, -4)), text(t.head<3>()));
        }
        QVERIFY(!near(camera.eye(), before, 0.1f));
        // Pitch stops short of the pole, where the camera's frame would be undefined.
        camera.orbit(0, 10);
        QCOMPARE(camera.pitch(), OrbitCamera::kMaxPitch);
        QVERIFY(camera.up().allFinite() && std::abs(camera.up().norm() - 1) < 1e-5f);
        QVERIFY(camera.eye().y() < 2 + 4);
    }

    void panMovesTheSceneWithTheCursor() {
        // The target was at the centre (50, 50); after a pan by (+10, -20) pixels it is seen at
        // (60, 30). The distance does not change.
        OrbitCamera camera = frontCamera(1);
        camera.setAngles(0.5f, 0.3f);
        camera.pan(10, -20, 100);
        const auto pixel = projectToPixel(camera.viewProjection(), Vec2(100, 100), Vec3::Zero());
        QVERIFY(pixel);
        QVERIFY2(std::abs(pixel->x() - 60) < 1e-3f && std::abs(pixel->y() - 30) < 1e-3f,
                 QByteArray::number(pixel->x()) + ", " + QByteArray::number(pixel->y()));
        QCOMPARE(camera.distance(), 5.0f);
        // 30 pixels at 10 pixels per metre: the target moved 1 m right and 2 m down on screen.
        QVERIFY(std::abs(camera.target().norm() - std::sqrt(5.0f)) < 1e-4f);
    }

    void zoomScalesTheDistance() {
        OrbitCamera camera = frontCamera(1);
        camera.zoom(0.5f);
        QCOMPARE(camera.distance(), 2.5f);
        camera.zoom(4);
        QCOMPARE(camera.distance(), 10.0f);
        QVERIFY(near(camera.eye(), Vec3(0, 0, 10)));
    }

    void frameFitsTheBoxInTheView() {
        const Vec3 min(-1, -0.5f, -2), max(3, 1.5f, 0);
        for (float aspect : {0.5f, 1.0f, 2.5f}) {
            for (float yaw : {0.0f, 1.0f, -2.5f}) {
                OrbitCamera camera;
                camera.setAspect(aspect);
                camera.setAngles(yaw, 0.6f);
                camera.setDistance(100);
                camera.frame(min, max);
                QVERIFY(near(camera.target(), Vec3(1, 0.5f, -1)));
                float largest = 0;
                for (int c = 0; c < 8; ++c) {
                    const Vec3 corner(c & 1 ? max.x() : min.x(), c & 2 ? max.y() : min.y(),
                                      c & 4 ? max.z() : min.z());
                    const Vec3 ndc = ndcOf(camera, corner);
                    QVERIFY2(std::abs(ndc.x()) <= 1 && std::abs(ndc.y()) <= 1 &&
                                 std::abs(ndc.z()) <= 1,
                             text(ndc));
                    largest = std::max({largest, std::abs(ndc.x()), std::abs(ndc.y())});
                }
                // Fitted, not lost in the distance: a corner reaches past half the view.
                QVERIFY2(largest > 0.5f, QByteArray::number(largest));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestPicking)
#include "test_picking.moc"
