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

// splitmix64 (Steele, Lea and Flood 2014; Vigna's public-domain splitmix64.c), written here from
// the published algorithm, apart from cfik_sweep's Rng: the state advances by the golden-ratio
// increment, the output is the state through the variant-13 finaliser.
std::vector<std::uint64_t> splitmix64_reference(std::uint64_t state, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) {
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    out.push_back(z ^ (z >> 31));
  }
  return out;
}

}  // namespace

// Attempt 0 is the state every sweep so far was drawn from (docs/sweep.md's runs reproduce):
// seed * 0x100000001B3 + run, and from it splitmix64's stream.
TEST(SweepDraws, FirstAttemptKeepsTheDocumentedState) {
  EXPECT_EQ(cfik::sweep::attempt_rng(1, 2, 0).s, 1ull * 0x100000001B3ull + 2ull);
  // Published splitmix64 outputs (not computed by the code under test, and recomputed with a
  // separate Python implementation when this test was written): state 0 gives
  // 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F, 0xF88BB8A8724C81EC (the output
  // of Vigna's splitmix64.c seeded with 0), and state 1234567 gives 6457827717110365317,
  // 3203168211198807973, 9817491932198370423, 4593380528125082431 (Rosetta Code's splitmix64
  // task). Seed 0 makes the state equal to the run number.
  EXPECT_EQ(stream(cfik::sweep::attempt_rng(0, 0, 0), 4),
            (std::vector<std::uint64_t>{0xE220A8397B1DCDAFull, 0x6E789E6AA1B965F4ull, 0x06C45D188009454Full,
                                        0xF88BB8A8724C81ECull}));
  EXPECT_EQ(stream(cfik::sweep::attempt_rng(0, 1234567, 0), 4),
            (std::vector<std::uint64_t>{6457827717110365317ull, 3203168211198807973ull, 9817491932198370423ull,
                                        4593380528125082431ull}));
  // The reference above is checked against the same published numbers, then compared with the
  // sweep's generator on a state of the documented form (seed 7, run 3: 0x70000000BE8).
  ASSERT_EQ(splitmix64_reference(1234567, 2), (std::vector<std::uint64_t>{6457827717110365317ull, 3203168211198807973ull}));
  EXPECT_EQ(cfik::sweep::attempt_rng(7, 3, 0).s, 0x70000000BE8ull);
  EXPECT_EQ(stream(cfik::sweep::attempt_rng(7, 3, 0), 16), splitmix64_reference(0x70000000BE8ull, 16));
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
