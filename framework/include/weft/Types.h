#pragma once
// Scalar and vector types shared by the framework and every plugin.
//
// Simulation state is single precision (Real = float) for memory bandwidth in the hot
// loops; parameter values are double so that reflection, YAML and the editor never round.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products, used by every geometric component
#include <cstdint>

namespace weft {

using Real = float;
using Vec2 = Eigen::Matrix<Real, 2, 1>;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Mat3 = Eigen::Matrix<Real, 3, 3>;
using Vec3d = Eigen::Vector3d;

using Index = std::int32_t;  // particle, spring and triangle indices

}  // namespace weft
