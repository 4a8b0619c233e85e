// The table of supported models and the run-time sphere helpers.
#include "cfik_cell/arm_registry.hpp"

#include "cfik/model/baxter_body.hpp"
#include "cfik/model/human.hpp"
#include "model_info.hpp"

namespace cfik::cell {
namespace {

const std::vector<ArmModelInfo>& arm_models() {
  static const std::vector<ArmModelInfo> models = {make_baxter_right(), make_baxter_left(), make_iiwa7(), make_iiwa14()};
  return models;
}

#define CFIK_CELL_BODY_VIEW(NS, SET) \
  ::cfik::cell::SphereSetView { #SET, NS::spheres_##SET::kSpheres, nullptr, NS::spheres_##SET::kCentre.data(), NS::spheres_##SET::kRadius.data() }

struct BodySet {
  std::string model;
  SphereSetView view;
};

const std::vector<BodySet>& body_sets() {
  namespace bb = ::cfik::model::baxter_body;
  namespace hu = ::cfik::model::human;
  static const std::vector<BodySet> sets = {
      {"baxter_body", CFIK_CELL_BODY_VIEW(bb, head)},  {"baxter_body", CFIK_CELL_BODY_VIEW(bb, torso)},
      {"baxter_body", CFIK_CELL_BODY_VIEW(bb, all)},   {"human", CFIK_CELL_BODY_VIEW(hu, coarse)},
      {"human", CFIK_CELL_BODY_VIEW(hu, detailed)},
  };
  return sets;
}

}  // namespace

bool ArmModelInfo::has_avoidance_set(const std::string& set) const {
  for (const auto& s : avoidance_sets) {
    if (s == set) return true;
  }
  return false;
}

std::string ArmModelInfo::avoidance_set_names() const {
  std::string out;
  for (const auto& s : avoidance_sets) out += (out.empty() ? "" : ", ") + s;
  return out;
}

const SphereSetView* ArmModelInfo::find_sphere_set(const std::string& set) const {
  for (const auto& s : sets) {
    if (s.name == set) return &s;
  }
  return nullptr;
}

const ArmModelInfo* find_arm_model(const std::string& name) {
  for (const auto& m : arm_models()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::string arm_model_names() {
  std::string out;
  for (const auto& m : arm_models()) out += (out.empty() ? "" : ", ") + m.name;
  return out;
}

const SphereSetView* find_body_set(const std::string& model, const std::string& set) {
  for (const auto& b : body_sets()) {
    if (b.model == model && b.view.name == set) return &b.view;
  }
  return nullptr;
}

void sphere_centres(const SphereSetView& set, const std::vector<Eigen::Isometry3d>& X_BL, std::vector<Sphere>& out) {
  out.resize(static_cast<std::size_t>(set.count));
  for (int i = 0; i < set.count; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const int link = set.link ? set.link[i] : 0;
    const Eigen::Vector3d c(set.centre[i][0], set.centre[i][1], set.centre[i][2]);
    out[ui].p = X_BL.at(static_cast<std::size_t>(link)) * c;
    out[ui].r = set.radius[i];
    out[ui].link = set.link ? link : -1;
    out[ui].v.setZero();
  }
}

}  // namespace cfik::cell
