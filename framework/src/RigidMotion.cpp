#include <weft/RigidMotion.h>

namespace weft {

void RigidMotion::declare(ParameterSet& params) {
    params.vec3("velocity", velocity, Vec3d::Zero())
        .unit("m/s")
        .group("Motion")
        .help("Constant velocity of the solid; the contact's friction drags the cloth along.");
    params.vec3("angular_velocity", angularVelocity, Vec3d::Zero())
        .unit("rad/s")
        .group("Motion")
        .help("Constant rotation of the solid about the pivot: the axis times the rate "
              "(right-handed), so [0, 3.1416, 0] turns it half a turn per second about +y.");
    params.vec3("pivot", pivot, Vec3d::Zero())
        .unit("m")
        .group("Motion")
        .help("The point the solid turns about, where it is at time 0; it moves with the "
              "velocity.");
}

Eigen::Isometry3d RigidMotion::at(double time) const {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const double rate = angularVelocity.norm();
    motion.translate(pivot + time * velocity);
    if (rate > 0) motion.rotate(Eigen::AngleAxisd(rate * time, angularVelocity / rate));
    motion.translate(-pivot);
    return motion;
}

}  // namespace weft
