#pragma once
// A constant rigid motion, the parameters every collider shares besides its response:
// `velocity` (m/s), `angular_velocity` (rad/s, the axis times the rate, right-handed) about
// `pivot` (m, where the pivot is at time 0; it travels with the velocity). At time t a point p
// of the solid as placed at time 0 is at pivot + velocity t + R(angular_velocity t) (p - pivot).

#include <weft/ParameterSet.h>
#include <weft/Types.h>

#include <Eigen/Geometry>

namespace weft {

struct RigidMotion {
    Vec3d velocity = Vec3d::Zero();
    Vec3d angularVelocity = Vec3d::Zero();
    Vec3d pivot = Vec3d::Zero();

    // Declares velocity, angular_velocity and pivot in group "Motion".
    void declare(ParameterSet& params);
    // The motion from time 0 to `time` (s), as a transform of world space.
    Eigen::Isometry3d at(double time) const;
};

}  // namespace weft
