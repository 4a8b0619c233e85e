// Kinematics benchmark: the generated headers vs orocos KDL, side by side, for Baxter's right arm
// and the iiwa 7 (both 7 DOF). Results and the command that made them: docs/benchmarks.md.
//
//   fk/<arm>/generated            link_frames (every link frame, joint axis, E) + ee_pose (4x4)
//   fk/<arm>/kdl                  ChainFkSolverPos_recursive::JntToCart (E)
//   fk_jacobian/<arm>/generated   link_frames + ee_pose + jacobian(frames) (6 x 7)
//   fk_jacobian/<arm>/kdl         JntToCart + ChainJntToJacSolver::JntToJac
//   spheres_<set>/<arm>/generated link_frames + centres + jacobians of every sphere of the set
//   spheres_<set>/<arm>/kdl       the same outputs with KDL's API (cfik::test::KdlSpheres): one
//                                 JntToCart for all segment frames, one JntToJac per link that
//                                 carries spheres, then per sphere frame * centre and
//                                 changeRefPoint of that link's Jacobian
//   baseline/sincos_x7            sin and cos of 7 angles with libm (std::sin, std::cos)
//   baseline/sincos_x7_generated  the same with detail::sincos, the one call of the generated
//                                 link_frames (7 angles padded to 8)
//
// Every iteration takes the next q of a ring of 1024 random configurations inside the limits, so
// nothing can be constant-folded or hoisted out of the loop, and every output goes through
// benchmark::DoNotOptimize, so no part of it can be dropped. Nothing allocates in the timed loops.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cfik/model/baxter_right.hpp"
#include "cfik/model/iiwa7.hpp"
#include "kdl_reference.hpp"

namespace {

constexpr std::size_t kRing = 1024;  // power of two: the index wraps with a mask
constexpr std::uint64_t kSeed = 20240601;

template <typename Chain>
using Q = Eigen::Matrix<double, Chain::kDof, 1>;

template <typename Chain>
std::vector<Q<Chain>> make_ring() {
  std::mt19937_64 rng(kSeed);
  std::vector<Q<Chain>> ring(kRing);
  for (auto& q : ring) {
    for (int i = 0; i < Chain::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      q[i] = std::uniform_real_distribution<double>(Chain::kQMin[k], Chain::kQMax[k])(rng);
    }
  }
  return ring;
}

template <typename Chain>
std::vector<KDL::JntArray> make_kdl_ring() {
  std::vector<KDL::JntArray> ring;
  for (const auto& q : make_ring<Chain>()) {
    KDL::JntArray jq(Chain::kDof);
    for (int i = 0; i < Chain::kDof; ++i) jq(static_cast<unsigned>(i)) = q[i];
    ring.push_back(jq);
  }
  return ring;
}

// What the benchmark needs of a generated model beyond its Chain: ee_pose, the sphere sets with
// their centres in link coordinates (for KDL), the KDL chain.
struct BaxterRight {
  static constexpr const char* kName = "baxter_right";
  using Chain = cfik::model::baxter_right::Chain;
  static void ee_pose(const Chain::Frames<double>& f, Eigen::Matrix4d& X) { cfik::model::baxter_right::ee_pose(f, X); }
  struct Compact {
    using Set = cfik::model::baxter_right::spheres_compact::Set;
    static constexpr const auto& kCentre_L = cfik::model::baxter_right::spheres_compact::kCentre_L;
  };
  struct Dense {
    using Set = cfik::model::baxter_right::spheres_dense::Set;
    static constexpr const auto& kCentre_L = cfik::model::baxter_right::spheres_dense::kCentre_L;
  };
  static KDL::Chain kdl() {
    namespace m = cfik::model::baxter_right;
    return CFIK_KDL_CHAIN(m);
  }
};

struct Iiwa7 {
  static constexpr const char* kName = "iiwa7";
  using Chain = cfik::model::iiwa7::Chain;
  static void ee_pose(const Chain::Frames<double>& f, Eigen::Matrix4d& X) { cfik::model::iiwa7::ee_pose(f, X); }
  struct Compact {
    using Set = cfik::model::iiwa7::spheres_compact::Set;
    static constexpr const auto& kCentre_L = cfik::model::iiwa7::spheres_compact::kCentre_L;
  };
  struct Dense {
    using Set = cfik::model::iiwa7::spheres_dense::Set;
    static constexpr const auto& kCentre_L = cfik::model::iiwa7::spheres_dense::kCentre_L;
  };
  static KDL::Chain kdl() {
    namespace m = cfik::model::iiwa7;
    return CFIK_KDL_CHAIN(m);
  }
};

template <typename M>
void generated_fk(benchmark::State& state) {
  using Chain = typename M::Chain;
  const auto ring = make_ring<Chain>();
  typename Chain::template Frames<double> f;
  Eigen::Matrix4d X_BE;
  std::size_t i = 0;
  for (auto _ : state) {
    Chain::link_frames(ring[i++ & (kRing - 1)], f);
    M::ee_pose(f, X_BE);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(X_BE);
  }
}

template <typename M>
void kdl_fk(benchmark::State& state) {
  const KDL::Chain chain = M::kdl();
  const auto ring = make_kdl_ring<typename M::Chain>();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame X_BE;
  std::size_t i = 0;
  for (auto _ : state) {
    fk.JntToCart(ring[i++ & (kRing - 1)], X_BE);
    benchmark::DoNotOptimize(X_BE);
  }
}

template <typename M>
void generated_fk_jacobian(benchmark::State& state) {
  using Chain = typename M::Chain;
  const auto ring = make_ring<Chain>();
  typename Chain::template Frames<double> f;
  Eigen::Matrix4d X_BE;
  Eigen::Matrix<double, 6, Chain::kDof> J;
  std::size_t i = 0;
  for (auto _ : state) {
    Chain::link_frames(ring[i++ & (kRing - 1)], f);
    M::ee_pose(f, X_BE);
    Chain::jacobian(f, J);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(X_BE);
    benchmark::DoNotOptimize(J);
  }
}

template <typename M>
void kdl_fk_jacobian(benchmark::State& state) {
  const KDL::Chain chain = M::kdl();
  const auto ring = make_kdl_ring<typename M::Chain>();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::Frame X_BE;
  KDL::Jacobian J(chain.getNrOfJoints());
  std::size_t i = 0;
  for (auto _ : state) {
    const KDL::JntArray& q = ring[i++ & (kRing - 1)];
    fk.JntToCart(q, X_BE);
    jac.JntToJac(q, J);
    benchmark::DoNotOptimize(X_BE);
    benchmark::DoNotOptimize(J.data);
  }
}

template <typename M, typename SetTraits>
void generated_spheres(benchmark::State& state) {
  using Chain = typename M::Chain;
  using Set = typename SetTraits::Set;
  const auto ring = make_ring<Chain>();
  typename Chain::template Frames<double> f;
  Eigen::Matrix<double, 3, Set::kSpheres> p_BS;
  std::array<Eigen::Matrix<double, 3, Chain::kDof>, static_cast<std::size_t>(Set::kSpheres)> J_BS;
  std::size_t i = 0;
  for (auto _ : state) {
    Chain::link_frames(ring[i++ & (kRing - 1)], f);
    Set::centres(f, p_BS);
    Set::jacobians(f, p_BS, J_BS);
    benchmark::DoNotOptimize(p_BS);
    benchmark::DoNotOptimize(J_BS);
  }
  state.counters["spheres"] = Set::kSpheres;
}

template <typename M, typename SetTraits>
void kdl_spheres(benchmark::State& state) {
  using Set = typename SetTraits::Set;
  const KDL::Chain chain = M::kdl();
  const auto ring = make_kdl_ring<typename M::Chain>();
  cfik::test::KdlSpheres<Set::kSpheres> kdl(chain, Set::kLink, SetTraits::kCentre_L);
  std::size_t i = 0;
  for (auto _ : state) {
    kdl.compute(ring[i++ & (kRing - 1)]);
    benchmark::DoNotOptimize(kdl.centres());
    benchmark::DoNotOptimize(kdl.jacobians());
  }
  state.counters["spheres"] = Set::kSpheres;
}

/// sin and cos of 7 varying angles with libm (GCC merges each pair into one sincos call): what
/// the generated link_frames paid before detail::sincos.
void baseline_sincos7(benchmark::State& state) {
  const auto ring = make_ring<cfik::model::iiwa7::Chain>();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = ring[i++ & (kRing - 1)];
    Eigen::Matrix<double, 7, 2> cs;
    for (int j = 0; j < 7; ++j) {
      const double qj = q[j];  // one value, so GCC merges the pair into one sincos call
      cs(j, 0) = std::cos(qj);
      cs(j, 1) = std::sin(qj);
    }
    benchmark::DoNotOptimize(cs);
  }
}

/// The same 7 angles through detail::sincos, as the generated link_frames calls it.
void baseline_sincos7_generated(benchmark::State& state) {
  const auto ring = make_ring<cfik::model::iiwa7::Chain>();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = ring[i++ & (kRing - 1)];
    const std::array<double, 8> x = {q[0], q[1], q[2], q[3], q[4], q[5], q[6], 0.0};
    std::array<double, 8> s;
    std::array<double, 8> c;
    cfik::model::iiwa7::detail::sincos(x, s, c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}

template <typename M>
void register_model() {
  const std::string arm = M::kName;
  benchmark::RegisterBenchmark(("fk/" + arm + "/generated").c_str(), generated_fk<M>);
  benchmark::RegisterBenchmark(("fk/" + arm + "/kdl").c_str(), kdl_fk<M>);
  benchmark::RegisterBenchmark(("fk_jacobian/" + arm + "/generated").c_str(), generated_fk_jacobian<M>);
  benchmark::RegisterBenchmark(("fk_jacobian/" + arm + "/kdl").c_str(), kdl_fk_jacobian<M>);
  benchmark::RegisterBenchmark(("spheres_compact/" + arm + "/generated").c_str(),
                               generated_spheres<M, typename M::Compact>);
  benchmark::RegisterBenchmark(("spheres_compact/" + arm + "/kdl").c_str(), kdl_spheres<M, typename M::Compact>);
  benchmark::RegisterBenchmark(("spheres_dense/" + arm + "/generated").c_str(), generated_spheres<M, typename M::Dense>);
  benchmark::RegisterBenchmark(("spheres_dense/" + arm + "/kdl").c_str(), kdl_spheres<M, typename M::Dense>);
}

}  // namespace

int main(int argc, char** argv) {
  register_model<BaxterRight>();
  register_model<Iiwa7>();
  benchmark::RegisterBenchmark("baseline/sincos_x7", baseline_sincos7);
  benchmark::RegisterBenchmark("baseline/sincos_x7_generated", baseline_sincos7_generated);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
