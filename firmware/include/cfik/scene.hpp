// The obstacles one arm avoids, in fixed-capacity storage (no heap): dynamic spheres (people,
// other arms' spheres, each with its velocity) and static boxes and cylinders. Everything is
// expressed in the arm's base frame B. docs/collision.md describes how the solver uses them.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "cfik/status.hpp"
#include "cfik/types.hpp"

namespace cfik {

/// Result of adding or replacing a scene entry. The scene is unchanged unless `ok`.
enum class AddResult : std::uint8_t {
  ok = 0,
  /// The scene already holds its compile-time capacity of this kind (or, for set_*, the index is
  /// not that of an existing entry).
  capacity_exceeded,
  /// A non-finite value, a radius or extent <= 0, a rotation not orthonormal within 1e-6 (or a
  /// reflection), or an owner below -1.
  invalid_input,
};

/// A short, stable name for logs. Real-time safe: yes.
constexpr const char* to_string(AddResult r) noexcept {
  switch (r) {
    case AddResult::ok: return "ok";
    case AddResult::capacity_exceeded: return "capacity_exceeded";
    case AddResult::invalid_input: return "invalid_input";
  }
  return "unknown";
}

/// A dynamic sphere: centre p_B (m) and velocity v_B (m/s) in the arm's base frame B, radius
/// radius_m (m). owner = -1 for the environment (a person's sphere), >= 0 the index of the arm it
/// belongs to (another arm's sphere, velocity from that arm's last step).
template <typename S>
struct SphereObstacle {
  Vec3<S> p_B = Vec3<S>::Zero();
  S radius_m = S(0);
  Vec3<S> v_B = Vec3<S>::Zero();
  std::int16_t owner = -1;
};

/// A static box: pose X_BO of its centre frame O in B, half extents half_extents_m (m) along O's
/// axes.
template <typename S>
struct BoxObstacle {
  Pose<S> X_BO;
  Vec3<S> half_extents_m = Vec3<S>::Zero();
};

/// A static solid cylinder: pose X_BO of its centre frame O in B (axis = z of O), radius radius_m
/// (m), half length half_length_m (m).
template <typename S>
struct CylinderObstacle {
  Pose<S> X_BO;
  S radius_m = S(0);
  S half_length_m = S(0);
};

namespace scene_detail {

template <typename S>
bool finite(S x) noexcept {
  return (Eigen::numext::isfinite)(x);
}
template <typename S>
bool positive(S x) noexcept {
  return finite(x) && x > S(0);
}
// Bounds far beyond any workcell, below which psi and the swept checks cannot overflow (in
// float as in double): positions (m), sizes (m), speeds (m/s). docs/collision.md, section 4.
inline constexpr double kMaxPosition_m = 1e4;
inline constexpr double kMaxSize_m = 1e3;
inline constexpr double kMaxSpeed_mps = 1e3;
template <typename S, int N>
bool bounded(const Eigen::Matrix<S, N, 1>& v, double limit) noexcept {
  return v.allFinite() && v.cwiseAbs().maxCoeff() <= static_cast<S>(limit);
}
template <typename S>
bool size_ok(S x) noexcept {
  return positive(x) && x <= static_cast<S>(kMaxSize_m);
}
template <typename S>
bool valid_rotation(const Mat3<S>& R) noexcept {
  if (!R.allFinite()) return false;
  const Mat3<S> err = R.transpose() * R - Mat3<S>::Identity();
  if (!(err.cwiseAbs().maxCoeff() <= S(1e-6))) return false;
  return R.determinant() > S(0);  // orthonormal with det -1 is a reflection
}

}  // namespace scene_detail

namespace scene_detail {
// A sphere's position, velocity and radius (is_valid adds its owner).
template <typename S>
bool sphere_geometry_ok(const SphereObstacle<S>& s) noexcept {
  return bounded(s.p_B, kMaxPosition_m) && bounded(s.v_B, kMaxSpeed_mps) && size_ok(s.radius_m);
}
}  // namespace scene_detail

/// Validation rules of the scene, usable on their own. Real-time safe: yes.
template <typename S>
bool is_valid(const SphereObstacle<S>& s) noexcept {
  return scene_detail::sphere_geometry_ok(s) && s.owner >= -1;
}
/// Real-time safe: yes.
template <typename S>
bool is_valid(const BoxObstacle<S>& b) noexcept {
  return scene_detail::valid_rotation(b.X_BO.R) && scene_detail::bounded(b.X_BO.p, scene_detail::kMaxPosition_m) &&
         scene_detail::size_ok(b.half_extents_m.x()) && scene_detail::size_ok(b.half_extents_m.y()) &&
         scene_detail::size_ok(b.half_extents_m.z());
}
/// Real-time safe: yes.
template <typename S>
bool is_valid(const CylinderObstacle<S>& c) noexcept {
  return scene_detail::valid_rotation(c.X_BO.R) && scene_detail::bounded(c.X_BO.p, scene_detail::kMaxPosition_m) &&
         scene_detail::size_ok(c.radius_m) && scene_detail::size_ok(c.half_length_m);
}

/// A capacity-free, read-only view of a scene, so that code taking a scene need not be a template
/// over the capacities. Valid while the scene lives and is not modified.
template <typename S>
struct SceneView {
  const SphereObstacle<S>* spheres = nullptr;
  int n_spheres = 0;
  const BoxObstacle<S>* boxes = nullptr;
  int n_boxes = 0;
  const CylinderObstacle<S>* cylinders = nullptr;
  int n_cylinders = 0;
};

/// The obstacles of one arm, all in its base frame B, with compile-time capacities. No heap; adds
/// beyond capacity and invalid entries are refused and leave the scene unchanged.
template <typename S, int MaxSpheres = 128, int MaxBoxes = 16, int MaxCylinders = 16>
class Scene {
  static_assert(MaxSpheres > 0 && MaxBoxes > 0 && MaxCylinders > 0, "capacities must be > 0");

 public:
  static constexpr int kMaxSpheres = MaxSpheres, kMaxBoxes = MaxBoxes, kMaxCylinders = MaxCylinders;

  /// Appends a dynamic sphere (frame B, m, m/s). ok; capacity_exceeded when full;
  /// invalid_input when is_valid() fails. Real-time safe: yes.
  AddResult add_sphere(const SphereObstacle<S>& s) noexcept {
    if (!is_valid(s)) return AddResult::invalid_input;
    if (n_spheres_ >= MaxSpheres) return AddResult::capacity_exceeded;
    spheres_[n_spheres_++] = s;
    return AddResult::ok;
  }
  /// Appends a static box (frame B). Same results as add_sphere. Real-time safe: yes.
  AddResult add_box(const BoxObstacle<S>& b) noexcept {
    if (!is_valid(b)) return AddResult::invalid_input;
    if (n_boxes_ >= MaxBoxes) return AddResult::capacity_exceeded;
    boxes_[n_boxes_++] = b;
    return AddResult::ok;
  }
  /// Appends a static cylinder (frame B). Same results as add_sphere. Real-time safe: yes.
  AddResult add_cylinder(const CylinderObstacle<S>& c) noexcept {
    if (!is_valid(c)) return AddResult::invalid_input;
    if (n_cylinders_ >= MaxCylinders) return AddResult::capacity_exceeded;
    cylinders_[n_cylinders_++] = c;
    return AddResult::ok;
  }

  /// Replaces sphere i (0 <= i < sphere_count()), e.g. to update a moving obstacle each cycle.
  /// invalid_input when the sphere is invalid, capacity_exceeded when i is not an existing index.
  /// Real-time safe: yes.
  AddResult set_sphere(int i, const SphereObstacle<S>& s) noexcept {
    if (!is_valid(s)) return AddResult::invalid_input;
    if (i < 0 || i >= n_spheres_) return AddResult::capacity_exceeded;
    spheres_[i] = s;
    return AddResult::ok;
  }

  /// Removes every entry (capacities unchanged). Real-time safe: yes.
  void clear() noexcept { n_spheres_ = n_boxes_ = n_cylinders_ = 0; }

  /// Real-time safe: yes.
  int sphere_count() const noexcept { return n_spheres_; }
  /// Real-time safe: yes.
  int box_count() const noexcept { return n_boxes_; }
  /// Real-time safe: yes.
  int cylinder_count() const noexcept { return n_cylinders_; }

  /// Entry i, 0 <= i < sphere_count() (checked by eigen_assert in debug builds; out of range is
  /// undefined in release). Real-time safe: yes.
  const SphereObstacle<S>& sphere(int i) const noexcept {
    eigen_assert(i >= 0 && i < n_spheres_);
    return spheres_[i];
  }
  /// Entry i, 0 <= i < box_count(). Real-time safe: yes.
  const BoxObstacle<S>& box(int i) const noexcept {
    eigen_assert(i >= 0 && i < n_boxes_);
    return boxes_[i];
  }
  /// Entry i, 0 <= i < cylinder_count(). Real-time safe: yes.
  const CylinderObstacle<S>& cylinder(int i) const noexcept {
    eigen_assert(i >= 0 && i < n_cylinders_);
    return cylinders_[i];
  }

  /// The capacity-free view of the current contents. Real-time safe: yes.
  SceneView<S> view() const noexcept {
    return SceneView<S>{spheres_, n_spheres_, boxes_, n_boxes_, cylinders_, n_cylinders_};
  }

 private:
  SphereObstacle<S> spheres_[static_cast<unsigned>(MaxSpheres)];
  BoxObstacle<S> boxes_[static_cast<unsigned>(MaxBoxes)];
  CylinderObstacle<S> cylinders_[static_cast<unsigned>(MaxCylinders)];
  int n_spheres_ = 0;
  int n_boxes_ = 0;
  int n_cylinders_ = 0;
};

}  // namespace cfik
