#include "cfik_cell/free_floor.hpp"

#include <limits>
#include <vector>

#include "cfik_cell/arm_registry.hpp"
#include "cfik_cell/geometry.hpp"
#include "cfik_cell/paths.hpp"

namespace cfik::cell {

FreeFloorCheck free_floor_gap(const Scenario& sc, double dt_s) {
  FreeFloorCheck out;
  out.min_gap_m = std::numeric_limits<double>::infinity();
  std::vector<std::vector<Sphere>> bodies(sc.bodies.size());
  for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
    const SphereSetView* set = find_body_set(sc.bodies[b].model, sc.bodies[b].set);
    if (set != nullptr) sphere_centres(*set, {sc.bodies[b].pose.isometry()}, bodies[b]);
  }
  std::vector<Sphere> person;
  auto keep = [&](double gap, double t, const std::string& human, const std::string& obstacle) {
    if (gap < out.min_gap_m) out = {gap, t, human, obstacle};
  };
  for (const auto& h : sc.humans) {
    const SphereSetView* avoid = find_body_set("human", h.avoidance_set);
    const SphereSetView* clear = find_body_set("human", h.clearance_set);
    if (avoid == nullptr || clear == nullptr) continue;  // the loader rejects these
    const HumanPath path(h, *avoid, *clear);
    const auto n = static_cast<long>(sc.duration_s / dt_s);
    for (long k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) * dt_s;
      path.spheres_W(t, true, person);
      for (const auto& s : person) {
        for (const auto& b : sc.boxes) keep(point_box_signed_distance(s.p, b.pose.isometry(), b.half_extents_m) - s.r, t, h.name, b.name);
        for (const auto& c : sc.cylinders) {
          keep(point_cylinder_signed_distance(s.p, c.pose.isometry(), c.radius_m, c.half_length_m) - s.r, t, h.name, c.name);
        }
        for (std::size_t b = 0; b < bodies.size(); ++b) {
          for (const auto& x : bodies[b]) keep(sphere_gap(s.p, s.r, x.p, x.r), t, h.name, sc.bodies[b].name);
        }
      }
    }
  }
  return out;
}

}  // namespace cfik::cell
