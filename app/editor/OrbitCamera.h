#pragma once
// The viewport's camera: it looks at a target from a distance, turned by a yaw around the
// world's y axis and a pitch above the horizon, with a perspective projection.
//
// Yaw 0 and pitch 0 put the eye on the target's +z side looking along -z, so a cloth in the
// xy plane is seen from its front. The pitch stays within [kMinPitch, kMaxPitch]: a little
// below the horizon at most, never upside down. With a ground (setGround) the eye also stays
// above it whenever the target is: the pitch is raised as far as that needs. The clip planes follow
// the distance, keeping the depth precision the same however far one zooms.

#include <weft/Types.h>

#include <optional>

namespace weft::editor {

using Mat4 = Eigen::Matrix4f;

// What a renderer draws with, taken from the camera once per paint.
struct CameraMatrices {
    Mat4 view = Mat4::Identity();
    Mat4 projection = Mat4::Identity();
    Vec3 eye = Vec3::Zero();
};

class OrbitCamera {
public:
    static constexpr float kMaxPitch = 1.5533430f;   // 89 degrees: never straight up or down
    static constexpr float kMinPitch = -0.3490659f;  // 20 degrees below the horizon
    // The eye keeps this far above the ground, as a fraction of the distance (at least 1 cm).
    static constexpr float kGroundClearance = 0.02f;
    // Yaw and pitch of a fresh camera: a little above the horizon, facing the xy plane.
    static constexpr float kDefaultYaw = 0.0f;
    static constexpr float kDefaultPitch = 0.25f;

    const Vec3& target() const { return target_; }
    void setTarget(const Vec3& target);
    float distance() const { return distance_; }
    void setDistance(float distance);        // clamped to [kMinDistance, kMaxDistance]
    float yaw() const { return yaw_; }       // radians
    float pitch() const { return pitch_; }   // radians, positive looks down at the target
    void setAngles(float yaw, float pitch);  // pitch clamped (see above)
    // The height of a horizontal ground (y up) the eye stays above; nullopt for none.
    void setGround(std::optional<float> height);
    std::optional<float> ground() const { return ground_; }
    // The lowest pitch allowed now: kMinPitch, raised to keep the eye above the ground.
    float minimumPitch() const;
    float fieldOfView() const { return fovY_; }  // vertical, degrees
    void setFieldOfView(float degrees);
    float aspect() const { return aspect_; }  // width / height
    void setAspect(float aspect);

    // Turns around the target by angles in radians (pitch clamped).
    void orbit(float deltaYaw, float deltaPitch);
    // Moves the target so that what was under the cursor follows it: a drag of (dx, dy)
    // widget pixels (y down) in a viewport `viewportHeight` pixels high moves the scene by
    // the same number of pixels at the target's depth.
    void pan(float dxPixels, float dyPixels, float viewportHeight);
    // Multiplies the distance (below 1 comes closer).
    void zoom(float factor);
    // Aims at the centre of the box and backs off until its bounding sphere fits the
    // narrower of the two fields of view, with a small margin. Keeps yaw and pitch.
    void frame(const Vec3& min, const Vec3& max);

    Vec3 eye() const;
    Vec3 forward() const;  // unit, from the eye towards the target
    Vec3 right() const;    // unit, horizontal
    Vec3 up() const;       // unit, completes the right-handed frame
    float nearPlane() const { return 0.01f * distance_; }
    float farPlane() const { return 1000.0f * distance_; }

    Mat4 view() const;
    Mat4 projection() const;
    Mat4 viewProjection() const { return projection() * view(); }
    CameraMatrices matrices() const { return {view(), projection(), eye()}; }

    static constexpr float kMinDistance = 1e-3f;
    static constexpr float kMaxDistance = 1e5f;

private:
    void keepAboveGround();  // raises the pitch to minimumPitch() when below it

    std::optional<float> ground_;
    Vec3 target_ = Vec3::Zero();
    float distance_ = 3.0f;
    float yaw_ = 0.0f;
    float pitch_ = 0.0f;
    float fovY_ = 45.0f;
    float aspect_ = 1.0f;
};

}  // namespace weft::editor
