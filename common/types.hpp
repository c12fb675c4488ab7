#pragma once
// Basic vector types shared by every module. Lengths in units of a, times in 1/γ̇ (physics notes).
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace caps {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Points = std::vector<Vec3>;          // one entry per membrane node
using Triangle = std::array<int, 3>;       // node indices, counter-clockwise seen from outside

}  // namespace caps
