// Helpers to describe one generated model at run time. Included only by src/models_*.cpp.
#pragma once

#include "arm_controller_impl.hpp"

namespace cfik::cell {

#define CFIK_CELL_SET_VIEW(NS, SET)                                                                  \
  ::cfik::cell::SphereSetView { #SET, NS::spheres_##SET::kSpheres, NS::spheres_##SET::kLink.data(), \
                                NS::spheres_##SET::kCentre_L.data(), NS::spheres_##SET::kRadius.data() }

template <class Chain>
ArmModelInfo chain_info(const std::string& name) {
  ArmModelInfo info;
  info.name = name;
  info.dof = Chain::kDof;
  info.q_min.assign(Chain::kQMin.begin(), Chain::kQMin.end());
  info.q_max.assign(Chain::kQMax.begin(), Chain::kQMax.end());
  info.v_max.assign(Chain::kVMax.begin(), Chain::kVMax.end());
  info.fk = [](const std::vector<double>& q, std::vector<Eigen::Isometry3d>& X_BL, Eigen::Isometry3d& X_BE) {
    Eigen::Matrix<double, Chain::kDof, 1> qv;
    for (int j = 0; j < Chain::kDof; ++j) qv[j] = q.at(static_cast<std::size_t>(j));
    typename Chain::template Frames<double> f;
    Chain::link_frames(qv, f);
    fill_frames<Chain>(f, X_BL, X_BE);
  };
  return info;
}

/// Adds a controller factory for (Chain, Set) under the set's name.
template <class Chain, class Set>
void add_controller(ArmModelInfo& info) {
  info.avoidance_sets.emplace_back(Set::kName);
  auto previous = info.make_controller;
  const std::string set_name = Set::kName;
  info.make_controller = [previous, set_name](const std::string& set, const ControllerConfig& c) -> std::unique_ptr<ArmController> {
    if (set == set_name) return std::make_unique<ArmControllerImpl<Chain, Set>>(c);
    return previous ? previous(set, c) : nullptr;
  };
}

ArmModelInfo make_baxter_right();
ArmModelInfo make_baxter_left();
ArmModelInfo make_iiwa7();
ArmModelInfo make_iiwa14();

}  // namespace cfik::cell
