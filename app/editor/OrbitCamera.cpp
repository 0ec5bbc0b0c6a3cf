#include "OrbitCamera.h"

#include <algorithm>
#include <cmath>

namespace weft::editor {

namespace {

constexpr float kPi = 3.14159265358979f;

float radians(float degrees) { return degrees * kPi / 180.0f; }

}  // namespace

void OrbitCamera::setTarget(const Vec3& target) {
    target_ = target;
    keepAboveGround();
}

void OrbitCamera::setDistance(float distance) {
    if (!std::isfinite(distance)) return;
    distance_ = std::clamp(distance, kMinDistance, kMaxDistance);
    keepAboveGround();
}

void OrbitCamera::setAngles(float yaw, float pitch) {
    // Keep the yaw in (-pi, pi] so that endless orbiting never loses float precision.
    yaw_ = std::remainder(yaw, 2.0f * kPi);
    pitch_ = std::clamp(pitch, kMinPitch, kMaxPitch);
    keepAboveGround();
}

void OrbitCamera::setGround(std::optional<float> height) {
    if (height && !std::isfinite(*height)) height.reset();
    ground_ = height;
    keepAboveGround();
}

float OrbitCamera::minimumPitch() const {
    if (!ground_) return kMinPitch;
    // The eye's height is target.y + distance sin(pitch); it must stay a clearance above the
    // ground. A target under the ground cannot be seen from above it: the highest pitch.
    const float clearance = std::max(kGroundClearance * distance_, 0.01f);
    const float s = (*ground_ + clearance - target_.y()) / distance_;
    if (s >= std::sin(kMaxPitch)) return kMaxPitch;
    return std::clamp(std::asin(std::max(s, -1.0f)), kMinPitch, kMaxPitch);
}

void OrbitCamera::keepAboveGround() { pitch_ = std::max(pitch_, minimumPitch()); }

void OrbitCamera::setFieldOfView(float degrees) { fovY_ = std::clamp(degrees, 5.0f, 150.0f); }

void OrbitCamera::setAspect(float aspect) {
    if (std::isfinite(aspect) && aspect > 0) aspect_ = aspect;
}

void OrbitCamera::orbit(float deltaYaw, float deltaPitch) {
    setAngles(yaw_ + deltaYaw, pitch_ + deltaPitch);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeight) {
    if (viewportHeight <= 0) return;
    // The height of the view at the target's depth, spread over the viewport's pixels.
    const float worldPerPixel = 2.0f * distance_ * std::tan(radians(fovY_) / 2.0f) / viewportHeight;
    // The scene follows the cursor, so the target moves the other way; widget y points down.
    target_ += (-dxPixels * right() + dyPixels * up()) * worldPerPixel;
    keepAboveGround();
}

void OrbitCamera::zoom(float factor) {
    if (factor > 0) setDistance(distance_ * factor);
}

void OrbitCamera::frame(const Vec3& min, const Vec3& max) {
    target_ = (min + max) / 2.0f;
    float radius = (max - min).norm() / 2.0f;
    if (!(radius > 1e-6f)) radius = 0.5f;  // a single point: show a metre around it
    const float halfY = radians(fovY_) / 2.0f;
    const float halfX = std::atan(std::tan(halfY) * aspect_);
    // A sphere of radius r seen from distance d fills a half-angle asin(r / d).
    const float margin = 1.05f;
    setDistance(margin * radius / std::sin(std::min(halfX, halfY)));
    keepAboveGround();
}

Vec3 OrbitCamera::eye() const {
    const float c = std::cos(pitch_);
    return target_ + distance_ * Vec3(c * std::sin(yaw_), std::sin(pitch_), c * std::cos(yaw_));
}

Vec3 OrbitCamera::forward() const { return (target_ - eye()).normalized(); }

Vec3 OrbitCamera::right() const {
    // Horizontal by construction: the pitch never reaches the poles.
    return Vec3(std::cos(yaw_), 0.0f, -std::sin(yaw_));
}

Vec3 OrbitCamera::up() const { return right().cross(forward()); }

Mat4 OrbitCamera::view() const {
    const Vec3 f = forward(), r = right(), u = up(), e = eye();
    Mat4 m = Mat4::Identity();
    m.block<1, 3>(0, 0) = r.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -r.dot(e);
    m(1, 3) = -u.dot(e);
    m(2, 3) = f.dot(e);
    return m;
}

Mat4 OrbitCamera::projection() const {
    // The OpenGL perspective matrix (gluPerspective): depth -1 at the near plane, +1 at far.
    const float n = nearPlane(), f = farPlane();
    const float t = 1.0f / std::tan(radians(fovY_) / 2.0f);
    Mat4 m = Mat4::Zero();
    m(0, 0) = t / aspect_;
    m(1, 1) = t;
    m(2, 2) = (f + n) / (n - f);
    m(2, 3) = 2.0f * f * n / (n - f);
    m(3, 2) = -1.0f;
    return m;
}

}  // namespace weft::editor
