// The KDL peers of the protocol, built from the generated model's DH constants. KDL is a
// benchmark/test oracle only; it never enters firmware/.
//
// Timeouts: KDL has none, so
// - NR_JL runs one Newton-Raphson iteration per CartToJnt call (maxiter = 1, the next call
//   continues from the previous output; the algorithm keeps no other state between
//   iterations), and the wrapper checks steady_clock after every iteration: a real 5 ms cut.
//   KDL's own stop test is per component (|e_i| <= eps), so eps = 1e-5 / sqrt(6) makes its
//   stop imply the protocol's ||e||_2 <= 1e-5.
// - LMA keeps its damping state inside one call, so it is called once with maxiter calibrated
//   at start-up to about 5 ms of iterations on this machine; a result that arrives after the
//   timeout is counted as a failure anyway. The weight L = (1,1,1,1,1,1) makes its stop test
//   exactly the protocol's ||e||_2 <= eps (KDL's default weights rotation by 0.01). LMA ignores
//   joint limits: its output is wrapped by multiples of 2 pi into the limits where possible
//   (inside the timed region); a solution that stays outside the limits is a failure.
//
// Nothing in this file is real-time safe: KDL allocates (KDL::Chain, JntArray, its solvers
// use Eigen dynamic matrices) and the wrappers read steady_clock. They are the peers being
// compared, timed as they are.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <chrono>
#include <cmath>
#include <memory>

#include "robots.hpp"

namespace cfik::bench {

using Clock = std::chrono::steady_clock;

inline KDL::Frame to_kdl(const Eigen::Matrix4d& X) {
  return KDL::Frame(KDL::Rotation(X(0, 0), X(0, 1), X(0, 2), X(1, 0), X(1, 1), X(1, 2), X(2, 0),
                                  X(2, 1), X(2, 2)),
                    KDL::Vector(X(0, 3), X(1, 3), X(2, 3)));
}

inline Eigen::Matrix4d from_kdl(const KDL::Frame& F) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X(r, c) = F.M(r, c);
    X(r, 3) = F.p(r);
  }
  return X;
}

/// base (fixed) -> one RotZ joint per standard DH row -> tool (fixed).
template <class R>
KDL::Chain make_kdl_chain() {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::None), to_kdl(to_matrix(R::kX_B0))));
  for (int j = 0; j < R::kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH(R::kDhA[u], R::kDhAlpha[u], R::kDhD[u], R::kDhOffset[u])));
  }
  chain.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::None), to_kdl(to_matrix(R::kX_NE))));
  return chain;
}

template <class R>
KDL::JntArray to_jnt(const typename R::Q& q) {
  KDL::JntArray a(static_cast<unsigned>(R::kDof));
  for (int j = 0; j < R::kDof; ++j) a(static_cast<unsigned>(j)) = q[j];
  return a;
}

template <class R>
typename R::Q from_jnt(const KDL::JntArray& a) {
  typename R::Q q;
  for (int j = 0; j < R::kDof; ++j) q[j] = a(static_cast<unsigned>(j));
  return q;
}

/// KDL's FK at q, for the start-up consistency check against the generated FK.
template <class R>
Eigen::Matrix4d kdl_fk(const KDL::Chain& chain, const typename R::Q& q) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame F;
  fk.JntToCart(to_jnt<R>(q), F);
  return from_kdl(F);
}

template <class R>
class KdlNrJl {
 public:
  explicit KdlNrJl(double eps)
      : chain_(make_kdl_chain<R>()),
        qmin_(static_cast<unsigned>(R::kDof)),
        qmax_(static_cast<unsigned>(R::kDof)),
        fk_(chain_),
        vel_(chain_),
        tmp_(static_cast<unsigned>(R::kDof)) {
    for (int j = 0; j < R::kDof; ++j) {
      qmin_(static_cast<unsigned>(j)) = R::kQMin[static_cast<std::size_t>(j)];
      qmax_(static_cast<unsigned>(j)) = R::kQMax[static_cast<std::size_t>(j)];
    }
    ik_ = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(chain_, qmin_, qmax_, fk_, vel_, 1u, eps);
  }

  /// Iterates until KDL reports convergence or the deadline passes.
  bool solve(const KDL::JntArray& seed, const KDL::Frame& X_BT, KDL::JntArray& q_out,
             Clock::time_point deadline) {
    tmp_ = seed;
    for (;;) {
      const int rc = ik_->CartToJnt(tmp_, X_BT, q_out);
      if (rc >= 0) return true;
      if (rc != KDL::SolverI::E_MAX_ITERATIONS_EXCEEDED) return false;
      if (Clock::now() >= deadline) return false;
      tmp_ = q_out;
    }
  }

 private:
  KDL::Chain chain_;
  KDL::JntArray qmin_, qmax_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> ik_;
  KDL::JntArray tmp_;
};

template <class R>
class KdlLma {
 public:
  KdlLma(double eps, int maxiter)
      : chain_(make_kdl_chain<R>()),
        ik_(chain_, Eigen::Matrix<double, 6, 1>::Ones(), eps, maxiter) {}

  bool solve(const KDL::JntArray& seed, const KDL::Frame& X_BT, KDL::JntArray& q_out) {
    const int rc = ik_.CartToJnt(seed, X_BT, q_out);
    for (int j = 0; j < R::kDof; ++j) {  // wrap by 2 pi into the limits where that is possible
      const auto u = static_cast<unsigned>(j);
      const double lo = R::kQMin[static_cast<std::size_t>(j)];
      const double hi = R::kQMax[static_cast<std::size_t>(j)];
      double v = q_out(u);
      if (!std::isfinite(v)) continue;
      if (v < lo || v > hi) v -= 2.0 * M_PI * std::ceil((v - hi) / (2.0 * M_PI));
      q_out(u) = v;
    }
    return rc >= 0;
  }

  int last_iterations() const { return ik_.lastNrOfIter; }

 private:
  KDL::Chain chain_;
  KDL::ChainIkSolverPos_LMA ik_;
};

}  // namespace cfik::bench
