// Generated FK vs an independent implementation: plain products of 4x4 DH matrices, written here
// from the conventions of docs/model-format.md, at 1000 random configurations inside the limits.
//
// Two oracles: one reads the DH constants of the header (kDhA, kDhAlpha, kDhD, kDhOffset, kX_B0,
// kX_NE), so it checks the generated code against its own table; one uses DH tables typed in here
// from robots.md §1.3 / §2.2, so it is independent of the model files and the generator too.
// Every link frame is compared, not only the end-effector, as are the joint axes of Frames.
//
// Also: the modified-DH test models (tests/model_gen/data/*_modified.yaml) agree with the standard
// tables of the same arm, at the end-effector and frame by frame.
#include <array>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "cfik/model/baxter_left.hpp"
#include "cfik/model/baxter_right.hpp"
#include "cfik/model/baxter_right_modified.hpp"
#include "cfik/model/iiwa14.hpp"
#include "cfik/model/iiwa7.hpp"
#include "cfik/model/iiwa7_modified.hpp"
#include "kinematics_testing.hpp"

namespace {

using cfik::test::Mat3;
using cfik::test::Mat4;
using cfik::test::Vec3;

constexpr double kTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;

Mat4 rot_x(double t) {
  Mat4 m = Mat4::Identity();
  m(1, 1) = std::cos(t);
  m(1, 2) = -std::sin(t);
  m(2, 1) = std::sin(t);
  m(2, 2) = std::cos(t);
  return m;
}

Mat4 rot_z(double t) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = std::cos(t);
  m(0, 1) = -std::sin(t);
  m(1, 0) = std::sin(t);
  m(1, 1) = std::cos(t);
  return m;
}

Mat4 trans(double x, double y, double z) {
  Mat4 m = Mat4::Identity();
  m(0, 3) = x;
  m(1, 3) = y;
  m(2, 3) = z;
  return m;
}

/// Standard (distal) DH: A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
Mat4 dh_standard(double a, double alpha, double d, double theta) {
  return rot_z(theta) * trans(0, 0, d) * trans(a, 0, 0) * rot_x(alpha);
}

/// Modified (proximal, Craig) DH: A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta) Tz(d).
Mat4 dh_modified(double a, double alpha, double d, double theta) {
  return rot_x(alpha) * trans(a, 0, 0) * rot_z(theta) * trans(0, 0, d);
}

struct DhRow {
  double a, alpha, d, offset;
};

/// A DH chain: X_B0, the rows, X_NE; link_pose(q, k) = X_B0 A_1 ... A_k, ee = link_pose(q, n) X_NE.
template <int N>
struct DhChain {
  bool modified = false;
  Mat4 X_B0 = Mat4::Identity();
  std::array<DhRow, N> rows{};
  Mat4 X_NE = Mat4::Identity();

  std::array<Mat4, N + 1> links(const Eigen::Matrix<double, N, 1>& q) const {
    std::array<Mat4, N + 1> X;
    X[0] = X_B0;
    for (int i = 0; i < N; ++i) {
      const DhRow& r = rows[static_cast<std::size_t>(i)];
      const double theta = q[i] + r.offset;
      const Mat4 A = modified ? dh_modified(r.a, r.alpha, r.d, theta) : dh_standard(r.a, r.alpha, r.d, theta);
      X[static_cast<std::size_t>(i) + 1] = X[static_cast<std::size_t>(i)] * A;
    }
    return X;
  }
};

/// The oracle built from the header's own constants.
template <int N>
DhChain<N> from_header(bool modified, const std::array<double, N>& a, const std::array<double, N>& alpha,
                       const std::array<double, N>& d, const std::array<double, N>& offset,
                       const std::array<double, 16>& X_B0, const std::array<double, 16>& X_NE) {
  DhChain<N> c;
  c.modified = modified;
  c.X_B0 = cfik::test::from_row_major(X_B0);
  c.X_NE = cfik::test::from_row_major(X_NE);
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) c.rows[i] = {a[i], alpha[i], d[i], offset[i]};
  return c;
}

#define CFIK_DH_FROM_HEADER(ns, modified) \
  from_header<ns::kDof>(modified, ns::kDhA, ns::kDhAlpha, ns::kDhD, ns::kDhOffset, ns::kX_B0, ns::kX_NE)

/// Max abs difference of position and rotation; the message is built only on failure.
::testing::AssertionResult pose_near(const Mat4& got, const Mat4& want, double tol) {
  const double dp = (got.topRightCorner<3, 1>() - want.topRightCorner<3, 1>()).cwiseAbs().maxCoeff();
  const double dR = (got.topLeftCorner<3, 3>() - want.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff();
  if (dp <= tol && dR <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "position differs by " << dp << ", rotation by " << dR << "\n got\n"
                                       << got << "\n want\n"
                                       << want;
}

/// Generated Frames vs the oracle: every link frame, the end-effector, every joint axis. With the
/// standard convention the axis of joint j is z of frame j-1 through its origin; with the modified
/// one z of frame j.
template <typename Chain, int N>
void compare_with_oracle(const DhChain<N>& oracle, int configs) {
  static_assert(Chain::kDof == N);
  std::mt19937_64 rng(cfik::test::kSeed);
  for (int n = 0; n < configs; ++n) {
    const auto q = cfik::test::random_q<Chain>(rng);
    typename Chain::template Frames<double> f;
    cfik::test::poison_frames(f);
    Chain::link_frames(q, f);
    ASSERT_TRUE(cfik::test::frames_all_finite(f)) << "link_frames left an output unwritten";
    const auto X = oracle.links(q);
    for (std::size_t k = 0; k <= static_cast<std::size_t>(N); ++k) {
      EXPECT_TRUE(pose_near(cfik::test::pose(f.R_BL[k], f.p_BL[k]), X[k], kTol))
          << Chain::kName << " config " << n << " link " << k;
    }
    EXPECT_TRUE(pose_near(cfik::test::pose(f.R_BE, f.p_BE), X[static_cast<std::size_t>(N)] * oracle.X_NE, kTol))
        << Chain::kName << " config " << n << " end-effector";
    for (std::size_t j = 0; j < static_cast<std::size_t>(N); ++j) {
      const Mat4& Xa = X[oracle.modified ? j + 1 : j];
      const Vec3 z = Xa.block<3, 1>(0, 2);
      EXPECT_LE((f.w_BJ[j] - z).cwiseAbs().maxCoeff(), kTol) << Chain::kName << " config " << n << " axis " << j;
      // p_BJ lies on the axis line through the frame origin.
      EXPECT_LE(z.cross(f.p_BJ[j] - Xa.block<3, 1>(0, 3)).norm(), kTol)
          << Chain::kName << " config " << n << " point on axis " << j;
    }
    if (::testing::Test::HasFailure()) return;  // one failing configuration is enough output
  }
}

TEST(FkVsPlainDh, HeaderConstantsEveryStandardArm) {
  namespace br = cfik::model::baxter_right;
  namespace bl = cfik::model::baxter_left;
  namespace i7 = cfik::model::iiwa7;
  namespace i14 = cfik::model::iiwa14;
  compare_with_oracle<br::Chain>(CFIK_DH_FROM_HEADER(br, false), cfik::test::kRandomConfigs);
  compare_with_oracle<bl::Chain>(CFIK_DH_FROM_HEADER(bl, false), cfik::test::kRandomConfigs);
  compare_with_oracle<i7::Chain>(CFIK_DH_FROM_HEADER(i7, false), cfik::test::kRandomConfigs);
  compare_with_oracle<i14::Chain>(CFIK_DH_FROM_HEADER(i14, false), cfik::test::kRandomConfigs);
}

TEST(FkVsPlainDh, HeaderConstantsModifiedArms) {
  namespace bm = cfik::model::baxter_right_modified;
  namespace im = cfik::model::iiwa7_modified;
  EXPECT_EQ(std::string(bm::kConvention), "modified");
  EXPECT_EQ(std::string(im::kConvention), "modified");
  compare_with_oracle<bm::Chain>(CFIK_DH_FROM_HEADER(bm, true), cfik::test::kRandomConfigs);
  compare_with_oracle<im::Chain>(CFIK_DH_FROM_HEADER(im, true), cfik::test::kRandomConfigs);
}

// The DH tables of robots.md, typed in here (not read from the model files or the header).
DhChain<7> baxter_right_from_robots_md() {
  DhChain<7> c;
  // §1.2: T_torso_0 = Trans(0.064027, -0.259027, 0.129626) Rz(-0.7854).
  c.X_B0 = trans(0.064027, -0.259027, 0.129626) * rot_z(-0.7854);
  // §1.3: a, alpha, d, theta offset.
  c.rows = {{{0.069, -kPi / 2, 0.27035, 0},
             {0, kPi / 2, 0, kPi / 2},
             {0.069, -kPi / 2, 0.36442, 0},
             {0, kPi / 2, 0, 0},
             {0.010, -kPi / 2, 0.37429, 0},
             {0, kPi / 2, 0, 0},
             {0, 0, 0.229525, 0}}};
  return c;  // hand = frame 7, no tool
}

DhChain<7> iiwa7_from_robots_md() {
  DhChain<7> c;  // §2.2: frame 0 = base, flange = frame 7
  c.rows = {{{0, -kPi / 2, 0.340, 0},
             {0, kPi / 2, 0, 0},
             {0, kPi / 2, 0.400, 0},
             {0, -kPi / 2, 0, 0},
             {0, -kPi / 2, 0.400, 0},
             {0, kPi / 2, 0, 0},
             {0, 0, 0.126, 0}}};
  return c;
}

TEST(FkVsPlainDh, IndependentTableBaxterRight) {
  compare_with_oracle<cfik::model::baxter_right::Chain>(baxter_right_from_robots_md(), cfik::test::kRandomConfigs);
}

TEST(FkVsPlainDh, IndependentTableIiwa7) {
  compare_with_oracle<cfik::model::iiwa7::Chain>(iiwa7_from_robots_md(), cfik::test::kRandomConfigs);
}

TEST(FkVsPlainDh, IndependentTableBaxterLeftIsTheMirroredBase) {
  // §1.2: the left arm differs only by its base, Trans(0.064027, +0.259027, 0.129626) Rz(+0.7854).
  DhChain<7> c = baxter_right_from_robots_md();
  c.X_B0 = trans(0.064027, 0.259027, 0.129626) * rot_z(0.7854);
  compare_with_oracle<cfik::model::baxter_left::Chain>(c, cfik::test::kRandomConfigs);
}

/// Modified frame i = standard frame (i-1) * Rz(q_i + offset_i) * Tz(d_i), with the modified
/// table's d and offset: both frames sit on joint axis i. (The tables share d_1..d_{n-1}; the
/// modified table moves d_n of the standard one into its tool.)
template <typename Standard, typename Modified, int N>
void compare_standard_modified(const std::array<double, N>& d, const std::array<double, N>& offset) {
  std::mt19937_64 rng(cfik::test::kSeed + 1);
  for (int n = 0; n < cfik::test::kRandomConfigs; ++n) {
    const auto q = cfik::test::random_q<Standard>(rng);
    const auto fs = cfik::test::frames_at<Standard>(q);
    const auto fm = cfik::test::frames_at<Modified>(q);
    EXPECT_TRUE(pose_near(cfik::test::pose(fm.R_BE, fm.p_BE), cfik::test::pose(fs.R_BE, fs.p_BE), kTol))
        << Modified::kName << " config " << n << " end-effector";
    EXPECT_TRUE(pose_near(cfik::test::pose(fm.R_BL[0], fm.p_BL[0]), cfik::test::pose(fs.R_BL[0], fs.p_BL[0]), kTol))
        << Modified::kName << " config " << n << " frame 0";
    for (std::size_t i = 1; i <= static_cast<std::size_t>(N); ++i) {
      const Mat4 want = cfik::test::pose(fs.R_BL[i - 1], fs.p_BL[i - 1]) * rot_z(q[static_cast<int>(i) - 1] + offset[i - 1]) *
                        trans(0, 0, d[i - 1]);
      EXPECT_TRUE(pose_near(cfik::test::pose(fm.R_BL[i], fm.p_BL[i]), want, kTol))
          << Modified::kName << " config " << n << " frame " << i;
      // Same physical joint axes.
      EXPECT_LE((fm.w_BJ[i - 1] - fs.w_BJ[i - 1]).cwiseAbs().maxCoeff(), kTol)
          << Modified::kName << " config " << n << " axis " << i;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(StandardVsModified, BaxterRight) {
  namespace br = cfik::model::baxter_right;
  namespace bm = cfik::model::baxter_right_modified;
  static_assert(br::kDof == bm::kDof);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(br::kQMin[i], bm::kQMin[i]);
    EXPECT_EQ(br::kQMax[i], bm::kQMax[i]);
  }
  compare_standard_modified<br::Chain, bm::Chain, 7>(bm::kDhD, bm::kDhOffset);
}

TEST(StandardVsModified, Iiwa7) {
  namespace i7 = cfik::model::iiwa7;
  namespace im = cfik::model::iiwa7_modified;
  compare_standard_modified<i7::Chain, im::Chain, 7>(im::kDhD, im::kDhOffset);
}

}  // namespace
