// Small fixed-size types shared by the whole real-time core. Frames follow the monogram notation
// of docs/architecture.md ("Frames and names"): p_BS is the position of S in frame B, X_BE the pose of E in B.
#pragma once

#include <Eigen/Core>

namespace cfik {

template <typename S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

/// A rigid pose: rotation R and translation p (x' = R x + p).
template <typename S>
struct Pose {
  Mat3<S> R = Mat3<S>::Identity();
  Vec3<S> p = Vec3<S>::Zero();
};

}  // namespace cfik
