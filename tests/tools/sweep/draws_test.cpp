// cfik_sweep's draws: reproducible per (seed, run, attempt), a redraw independent of the draw
// it replaces, and the documented percentile.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cfik_sweep/draws.hpp"

namespace {

std::vector<std::uint64_t> stream(cfik::sweep::Rng rng, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(rng.next());
  return out;
}

}  // namespace

// Attempt 0 is the state every sweep so far was drawn from (docs/sweep.md's runs reproduce).
TEST(SweepDraws, FirstAttemptKeepsTheDocumentedState) {
  EXPECT_EQ(cfik::sweep::attempt_rng(1, 2, 0).s, 1ull * 0x100000001B3ull + 2ull);
  EXPECT_EQ(stream(cfik::sweep::attempt_rng(7, 3, 0), 4), stream(cfik::sweep::attempt_rng(7, 3, 0), 4));
}

// A redraw must not reuse the rejected draw's numbers: before, attempt a + 1 was attempt a's
// stream moved along by one number, so the rejected dy became the new dx, and so on.
TEST(SweepDraws, RedrawsShareNoNumberWithTheDrawsBefore) {
  for (std::uint64_t run = 0; run < 50; ++run) {
    std::vector<std::uint64_t> seen;
    for (std::uint64_t attempt = 0; attempt < 5; ++attempt) {
      for (const std::uint64_t x : stream(cfik::sweep::attempt_rng(1, run, attempt), 16)) {
        EXPECT_EQ(std::count(seen.begin(), seen.end(), x), 0) << "run " << run << " attempt " << attempt;
        seen.push_back(x);
      }
    }
  }
}

TEST(SweepDraws, DrawsStayInTheirRanges) {
  cfik::cell::SweepSpec sp;
  sp.dx_m = {-0.1, 0.2};
  sp.speed = {0.5, 2.0};
  for (std::uint64_t run = 0; run < 200; ++run) {
    cfik::sweep::Rng rng = cfik::sweep::attempt_rng(3, run, run % 3);
    const cfik::sweep::Draw d = cfik::sweep::draw_once(rng, sp);
    EXPECT_GE(d.dx_m, -0.1);
    EXPECT_LT(d.dx_m, 0.2);
    EXPECT_GE(d.speed, 0.5);
    EXPECT_LT(d.speed, 2.0);
  }
}

TEST(SweepDraws, PercentileIsTheRoundedRank) {
  EXPECT_TRUE(std::isnan(cfik::sweep::percentile({}, 0.5)));
  EXPECT_EQ(cfik::sweep::percentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_EQ(cfik::sweep::percentile({4, 1, 3, 2}, 0.5), 3.0);  // round(1.5) = 2: the upper middle
  EXPECT_EQ(cfik::sweep::percentile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_EQ(cfik::sweep::percentile({5, 1, 3}, 0.5), 3.0);
}
