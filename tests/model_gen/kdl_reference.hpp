// orocos KDL as an independent reference for the generated kinematics (tests and benchmarks only;
// never in firmware).
//
// kdl_chain() builds a KDL::Chain from a standard DH table with KDL::Frame::DH: a fixed segment
// for the base transform X_B0, one RotZ segment per joint (segment pose Rz(q) DH(a, alpha, d,
// offset) = Rz(q + offset) Tz(d) Tx(a) Rx(alpha)), a fixed segment for the tool X_NE. So the first
// k + 1 segments end at link frame k.
//
// KdlSpheres computes sphere centres and their 3 x n position Jacobians the way one would with
// KDL's public API and no hand-written kinematics: one FK pass for all segment frames
// (ChainFkSolverPos_recursive, vector overload), one ChainJntToJacSolver::JntToJac per distinct
// link that carries spheres, then per sphere the link Jacobian with its reference point moved to
// the centre (KDL::changeRefPoint). The buffers are allocated once, in the constructor.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

namespace cfik::test {

/// A row-major 4x4 constant of a generated header as a KDL frame.
inline KDL::Frame to_kdl(const std::array<double, 16>& a) {
  return KDL::Frame(KDL::Rotation(a[0], a[1], a[2], a[4], a[5], a[6], a[8], a[9], a[10]),
                    KDL::Vector(a[3], a[7], a[11]));
}

inline Eigen::Matrix4d from_kdl(const KDL::Frame& F) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X(r, c) = F.M(r, c);
    X(r, 3) = F.p(r);
  }
  return X;
}

template <std::size_t N>
KDL::Chain kdl_chain(const std::array<double, N>& a, const std::array<double, N>& alpha,
                     const std::array<double, N>& d, const std::array<double, N>& offset,
                     const std::array<double, 16>& X_B0, const std::array<double, 16>& X_NE) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), to_kdl(X_B0)));
  for (std::size_t i = 0; i < N; ++i) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a[i], alpha[i], d[i], offset[i])));
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), to_kdl(X_NE)));
  return chain;
}

/// kdl_chain() of a generated standard-DH model namespace.
#define CFIK_KDL_CHAIN(ns) \
  ::cfik::test::kdl_chain(ns::kDhA, ns::kDhAlpha, ns::kDhD, ns::kDhOffset, ns::kX_B0, ns::kX_NE)

template <int kSpheres>
class KdlSpheres {
 public:
  static constexpr std::size_t kN = static_cast<std::size_t>(kSpheres);

  KdlSpheres(const KDL::Chain& chain, const std::array<int, kN>& link,
             const std::array<std::array<double, 3>, kN>& centre_L)
      : fk_(chain), jac_(chain), frames_(chain.getNrOfSegments()), link_(link) {
    std::array<bool, 64> used{};
    for (std::size_t s = 0; s < kN; ++s) {
      centre_[s] = KDL::Vector(centre_L[s][0], centre_L[s][1], centre_L[s][2]);
      used[static_cast<std::size_t>(link[s])] = true;
    }
    for (std::size_t k = 0; k < used.size(); ++k) {
      if (used[k]) links_.push_back(static_cast<int>(k));
    }
    link_jac_.assign(chain.getNrOfSegments(), KDL::Jacobian(chain.getNrOfJoints()));
    for (auto& J : J_) J.resize(chain.getNrOfJoints());
  }

  /// Centres p[s] and Jacobians J[s] (6 x n; rows 0..2 are the position Jacobian) at q.
  void compute(const KDL::JntArray& q) {
    fk_.JntToCart(q, frames_);
    for (const int k : links_) {
      auto& Jk = link_jac_[static_cast<std::size_t>(k)];
      KDL::SetToZero(Jk);
      jac_.JntToJac(q, Jk, k + 1);  // the first k + 1 segments end at link frame k
    }
    for (std::size_t s = 0; s < kN; ++s) {
      const auto k = static_cast<std::size_t>(link_[s]);
      p_[s] = frames_[k] * centre_[s];
      KDL::changeRefPoint(link_jac_[k], frames_[k].M * centre_[s], J_[s]);
    }
  }

  const std::array<KDL::Vector, kN>& centres() const { return p_; }
  const std::array<KDL::Jacobian, kN>& jacobians() const { return J_; }

 private:
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_;
  std::vector<KDL::Frame> frames_;
  std::vector<KDL::Jacobian> link_jac_;
  std::vector<int> links_;
  std::array<int, kN> link_;
  std::array<KDL::Vector, kN> centre_;
  std::array<KDL::Vector, kN> p_;
  std::array<KDL::Jacobian, kN> J_;
};

}  // namespace cfik::test
