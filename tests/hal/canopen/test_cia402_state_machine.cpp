// CiA 402 state machine: every statusword, every controlword, every (state, goal) walk.
// The expectations come from the standard's tables written out here independently
// (bit-pattern strings as in docs: 'x' = don't care, most significant bit first).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "cfik_hal/canopen/cia402.hpp"
#include "cfik_hal/canopen/cia402_drive.hpp"

namespace cfik::hal::canopen {
namespace {

using S = Cia402State;

// "x01x 0111" -> (mask, value) over the low byte.
struct Pattern {
  std::uint16_t mask = 0;
  std::uint16_t value = 0;
  bool matches(std::uint16_t w) const { return (w & mask) == value; }
};

Pattern parse(const char* text) {
  Pattern p;
  int bit = 7;
  for (const char* c = text; *c != '\0'; ++c) {
    if (*c == ' ') continue;
    const auto b = static_cast<std::uint16_t>(1u << bit);
    if (*c == '1') p.value = static_cast<std::uint16_t>(p.value | b);
    if (*c != 'x') p.mask = static_cast<std::uint16_t>(p.mask | b);
    --bit;
  }
  EXPECT_EQ(bit, -1) << text;
  return p;
}

struct Row {
  S state;
  const char* pattern;
};

// The CiA 402 statusword table. (shared/facts/canopen.md writes "xx0x 0000" for not ready to
// switch on; the standard's row is "x0xx 0000", mask 0x4F, as drive stacks implement it:
// with bit 6 free, 0x0040 would be both not ready and switch on disabled.)
const Row kTable[] = {
    {S::not_ready_to_switch_on, "x0xx 0000"}, {S::switch_on_disabled, "x1xx 0000"},
    {S::ready_to_switch_on, "x01x 0001"},     {S::switched_on, "x01x 0011"},
    {S::operation_enabled, "x01x 0111"},      {S::quick_stop_active, "x00x 0111"},
    {S::fault_reaction_active, "x0xx 1111"},  {S::fault, "x0xx 1000"},
};

const S kAllStates[] = {S::not_ready_to_switch_on, S::switch_on_disabled, S::ready_to_switch_on,
                        S::switched_on, S::operation_enabled, S::quick_stop_active,
                        S::fault_reaction_active, S::fault, S::unknown};

const Cia402Goal kAllGoals[] = {Cia402Goal::operation_enabled, Cia402Goal::switched_on,
                                Cia402Goal::ready_to_switch_on, Cia402Goal::switch_on_disabled,
                                Cia402Goal::quick_stop};

TEST(Statusword, EveryValueDecodesToExactlyOneStateOfTheTable) {
  int per_state[9] = {};
  for (std::uint32_t w = 0; w <= 0xFFFFu; ++w) {
    const auto word = static_cast<std::uint16_t>(w);
    int matches = 0;
    S expected = S::unknown;
    for (const Row& r : kTable) {
      if (parse(r.pattern).matches(word)) {
        ++matches;
        expected = r.state;
      }
    }
    ASSERT_LE(matches, 1) << "table rows overlap at " << w;
    const S got = decode_statusword(word);
    ASSERT_EQ(got, expected) << "statusword 0x" << std::hex << w;
    ++per_state[static_cast<int>(got)];
  }
  // 5 fixed bits -> 2^11 values, 6 fixed bits -> 2^10 values.
  EXPECT_EQ(per_state[static_cast<int>(S::not_ready_to_switch_on)], 2048);
  EXPECT_EQ(per_state[static_cast<int>(S::switch_on_disabled)], 2048);
  EXPECT_EQ(per_state[static_cast<int>(S::ready_to_switch_on)], 1024);
  EXPECT_EQ(per_state[static_cast<int>(S::switched_on)], 1024);
  EXPECT_EQ(per_state[static_cast<int>(S::operation_enabled)], 1024);
  EXPECT_EQ(per_state[static_cast<int>(S::quick_stop_active)], 1024);
  EXPECT_EQ(per_state[static_cast<int>(S::fault_reaction_active)], 2048);
  EXPECT_EQ(per_state[static_cast<int>(S::fault)], 2048);
  EXPECT_EQ(per_state[static_cast<int>(S::unknown)], 65536 - 12288);
}

TEST(Statusword, LibraryTableEqualsTheStandardsTable) {
  ASSERT_EQ(std::size(kStatuswordTable), std::size(kTable));
  for (std::size_t i = 0; i < std::size(kTable); ++i) {
    const Pattern p = parse(kTable[i].pattern);
    EXPECT_EQ(kStatuswordTable[i].state, kTable[i].state);
    EXPECT_EQ(kStatuswordTable[i].mask, p.mask) << kTable[i].pattern;
    EXPECT_EQ(kStatuswordTable[i].value, p.value) << kTable[i].pattern;
  }
}

TEST(Statusword, EncodeRoundTripsAndTypicalDriveWords) {
  for (S s : kAllStates) EXPECT_EQ(decode_statusword(encode_statusword(s)), s) << to_string(s);
  // Words real drives send: voltage enabled, remote, target reached set on top.
  EXPECT_EQ(decode_statusword(0x0637), S::operation_enabled);
  EXPECT_EQ(decode_statusword(0x0231), S::ready_to_switch_on);
  EXPECT_EQ(decode_statusword(0x0250), S::switch_on_disabled);
  EXPECT_EQ(decode_statusword(0x0218), S::fault);
  EXPECT_EQ(decode_statusword(0x0217), S::quick_stop_active);
  EXPECT_EQ(decode_statusword(sw::kReadyToSwitchOn | sw::kSwitchedOn | sw::kOperationEnabled |
                              sw::kQuickStop | sw::kVoltageEnabled),
            S::operation_enabled);
  EXPECT_EQ(decode_statusword(0x0001), S::unknown) << "ready without quick-stop bit is undefined";
}

TEST(Controlword, CommandValuesAreTheStandards) {
  EXPECT_EQ(cw::kShutdown, 0x0006);
  EXPECT_EQ(cw::kSwitchOnCmd, 0x0007);
  EXPECT_EQ(cw::kEnableOperationCmd, 0x000F);
  EXPECT_EQ(cw::kDisableVoltage, 0x0000);
  EXPECT_EQ(cw::kQuickStopCmd, 0x0002);
  EXPECT_EQ(cw::kFaultResetCmd, 0x0080);
  EXPECT_EQ(cw::kDisableOperation, 0x0007);
}

TEST(Controlword, EveryValueDecodesPerTheCommandTable) {
  struct Cmd {
    DeviceCommand command;
    const char* pattern;  // bits 7..0, bit 7 = 0 for all but fault reset
  };
  const Cmd table[] = {
      {DeviceCommand::disable_voltage, "0xxx xx0x"}, {DeviceCommand::quick_stop, "0xxx x01x"},
      {DeviceCommand::shutdown, "0xxx x110"},        {DeviceCommand::switch_on, "0xxx 0111"},
      {DeviceCommand::enable_operation, "0xxx 1111"},
  };
  for (std::uint32_t w = 0; w <= 0xFFFFu; ++w) {
    const auto word = static_cast<std::uint16_t>(w);
    // With bit 7 low before: a high bit 7 is a rising edge, i.e. fault reset.
    DeviceCommand expected = DeviceCommand::fault_reset;
    int matches = (word & 0x80u) != 0u ? 1 : 0;
    for (const Cmd& c : table) {
      if (parse(c.pattern).matches(word)) {
        ++matches;
        expected = c.command;
      }
    }
    ASSERT_EQ(matches, 1) << std::hex << w;
    ASSERT_EQ(decode_controlword(word, 0x0000), expected) << std::hex << w;
    // Bit 7 already high before: no edge, no command.
    if ((word & 0x80u) != 0u) {
      ASSERT_EQ(decode_controlword(word, 0x0080), DeviceCommand::none);
    }
  }
}

TEST(DriveModel, EveryNumberedTransition) {
  struct Case {
    S from;
    std::uint16_t controlword;
    S to;
    int transition;
  };
  const Case cases[] = {
      {S::not_ready_to_switch_on, 0x0000, S::switch_on_disabled, 1},
      {S::switch_on_disabled, 0x0006, S::ready_to_switch_on, 2},
      {S::ready_to_switch_on, 0x0007, S::switched_on, 3},
      {S::switched_on, 0x000F, S::operation_enabled, 4},
      {S::operation_enabled, 0x0007, S::switched_on, 5},
      {S::switched_on, 0x0006, S::ready_to_switch_on, 6},
      {S::ready_to_switch_on, 0x0000, S::switch_on_disabled, 7},
      {S::ready_to_switch_on, 0x0002, S::switch_on_disabled, 7},
      {S::operation_enabled, 0x0006, S::ready_to_switch_on, 8},
      {S::operation_enabled, 0x0000, S::switch_on_disabled, 9},
      {S::switched_on, 0x0000, S::switch_on_disabled, 10},
      {S::switched_on, 0x0002, S::switch_on_disabled, 10},
      {S::operation_enabled, 0x0002, S::quick_stop_active, 11},
      {S::quick_stop_active, 0x0000, S::switch_on_disabled, 12},
      {S::fault_reaction_active, 0x0000, S::fault, 14},
      {S::fault, 0x0080, S::switch_on_disabled, 15},
      {S::quick_stop_active, 0x000F, S::operation_enabled, 16},
      // Commands that do not apply leave the state alone.
      {S::switch_on_disabled, 0x000F, S::switch_on_disabled, 0},
      {S::fault, 0x000F, S::fault, 0},
      {S::operation_enabled, 0x0080, S::operation_enabled, 0},
      {S::unknown, 0x0006, S::unknown, 0},
  };
  for (const Case& c : cases) {
    const DriveTransition t = drive_apply(c.from, c.controlword, 0x0000);
    EXPECT_EQ(t.state, c.to) << to_string(c.from) << " + 0x" << std::hex << c.controlword;
    EXPECT_EQ(t.transition, c.transition) << to_string(c.from);
  }
  EXPECT_EQ(drive_apply(S::fault, 0x0080, 0x0080).state, S::fault) << "no edge, no reset";
  EXPECT_EQ(drive_fault_occurs().state, S::fault_reaction_active);
  EXPECT_EQ(drive_fault_occurs().transition, 13);
}

// Walks master and drive model together; returns the states visited and checks each step.
std::vector<S> walk(S start, Cia402Goal goal, std::uint16_t prev, std::vector<int>* transitions) {
  std::vector<S> visited{start};
  S state = start;
  for (int step = 0; step < 12 && !goal_reached(state, goal); ++step) {
    const ControlwordStep m = next_controlword(state, goal, prev);
    EXPECT_EQ(m.controlword & ~0x008Fu, 0u) << "only bits 0-3 and 7";
    const DriveTransition d = drive_apply(state, m.controlword, prev);
    if (d.transition == 1 || d.transition == 14) {
      EXPECT_EQ(m.transition, 0) << "automatic transitions are not requested";
    } else {
      EXPECT_EQ(m.transition, d.transition) << "master and drive disagree in " << to_string(state);
    }
    if (m.transition != 0) transitions->push_back(m.transition);
    prev = m.controlword;
    state = d.state;
    visited.push_back(state);
  }
  return visited;
}

// Where each goal ends, written here from CiA 402's state names rather than taken from
// goal_reached (which the walk uses to stop): a quick stop ends in quick stop active, or in
// switch on disabled where the drive was not operation enabled (transitions 7 and 10) or has
// left quick stop active (12).
bool ends_at_goal(S end, Cia402Goal goal) {
  switch (goal) {
    case Cia402Goal::operation_enabled:
      return end == S::operation_enabled;
    case Cia402Goal::switched_on:
      return end == S::switched_on;
    case Cia402Goal::ready_to_switch_on:
      return end == S::ready_to_switch_on;
    case Cia402Goal::switch_on_disabled:
      return end == S::switch_on_disabled;
    case Cia402Goal::quick_stop:
      return end == S::quick_stop_active || end == S::switch_on_disabled;
  }
  return false;
}

TEST(GoalReached, AgreesWithTheStandardsStatesForEveryStateAndGoal) {
  int reached = 0;
  for (S state : kAllStates) {
    for (Cia402Goal goal : kAllGoals) {
      EXPECT_EQ(goal_reached(state, goal), ends_at_goal(state, goal)) << to_string(state);
      reached += ends_at_goal(state, goal) ? 1 : 0;
    }
  }
  EXPECT_EQ(reached, 6) << "one state per goal, two for quick stop";
}

TEST(NextControlword, FromEveryStateEveryGoalIsReachedOrTheFaultIsKept) {
  for (S start : kAllStates) {
    for (Cia402Goal goal : kAllGoals) {
      for (std::uint16_t prev : {std::uint16_t{0x0000}, std::uint16_t{0x0080}, std::uint16_t{0x000F}}) {
        std::vector<int> tr;
        const std::vector<S> v = walk(start, goal, prev, &tr);
        const S end = v.back();
        const bool faulted = start == S::fault || start == S::fault_reaction_active;
        const bool low_goal = goal == Cia402Goal::switch_on_disabled || goal == Cia402Goal::quick_stop;
        if (start == S::unknown) {
          EXPECT_EQ(next_controlword(start, goal, prev).controlword, prev) << "hold on unknown";
          EXPECT_EQ(end, S::unknown);
        } else if (faulted && low_goal) {
          EXPECT_EQ(end, S::fault) << "no automatic fault reset when going down";
        } else {
          EXPECT_TRUE(ends_at_goal(end, goal)) << "from " << to_string(start) << " ended in " << to_string(end);
          EXPECT_LE(v.size(), 7u) << "at most 6 steps";
        }
      }
    }
  }
}

TEST(NextControlword, FaultResetPathToOperationEnabled) {
  std::vector<int> tr;
  // Fault reaction: wait (14 is automatic, bit 7 is sent low), then the rising edge (15).
  EXPECT_EQ(walk(S::fault_reaction_active, Cia402Goal::operation_enabled, 0x0080, &tr),
            (std::vector<S>{S::fault_reaction_active, S::fault, S::switch_on_disabled,
                            S::ready_to_switch_on, S::switched_on, S::operation_enabled}));
  EXPECT_EQ(tr, (std::vector<int>{15, 2, 3, 4}));
  // Fault with bit 7 already high: one cycle to clear it, then the edge.
  tr.clear();
  EXPECT_EQ(walk(S::fault, Cia402Goal::operation_enabled, 0x0080, &tr),
            (std::vector<S>{S::fault, S::fault, S::switch_on_disabled, S::ready_to_switch_on,
                            S::switched_on, S::operation_enabled}));
  EXPECT_EQ(tr, (std::vector<int>{15, 2, 3, 4}));

  const ControlwordStep clear = next_controlword(S::fault, Cia402Goal::operation_enabled, 0x0080);
  EXPECT_EQ(clear.controlword & cw::kFaultReset, 0u);
  EXPECT_EQ(clear.transition, 0);
  const ControlwordStep edge = next_controlword(S::fault, Cia402Goal::operation_enabled, clear.controlword);
  EXPECT_EQ(edge.controlword, cw::kFaultResetCmd);
  EXPECT_EQ(edge.transition, 15);
}

TEST(NextControlword, StandardSequencesAndHolds) {
  using G = Cia402Goal;
  EXPECT_EQ(next_controlword(S::switch_on_disabled, G::operation_enabled, 0).controlword, 0x0006);
  EXPECT_EQ(next_controlword(S::ready_to_switch_on, G::operation_enabled, 0).controlword, 0x0007);
  EXPECT_EQ(next_controlword(S::switched_on, G::operation_enabled, 0).controlword, 0x000F);
  const ControlwordStep hold = next_controlword(S::operation_enabled, G::operation_enabled, 0x000F);
  EXPECT_EQ(hold.controlword, 0x000F);
  EXPECT_EQ(hold.transition, 0);
  const ControlwordStep qs = next_controlword(S::operation_enabled, G::quick_stop, 0x000F);
  EXPECT_EQ(qs.controlword, 0x0002);
  EXPECT_EQ(qs.transition, 11);
  EXPECT_EQ(next_controlword(S::quick_stop_active, G::quick_stop, 0x0002).controlword, 0x0002);
  const ControlwordStep leave = next_controlword(S::quick_stop_active, G::operation_enabled, 0x0002);
  EXPECT_EQ(leave.controlword, 0x0000);
  EXPECT_EQ(leave.transition, 12);
  EXPECT_EQ(next_controlword(S::operation_enabled, G::switched_on, 0x000F).transition, 5);
  EXPECT_EQ(next_controlword(S::operation_enabled, G::ready_to_switch_on, 0x000F).transition, 8);
  EXPECT_EQ(next_controlword(S::operation_enabled, G::switch_on_disabled, 0x000F).transition, 9);
  EXPECT_EQ(next_controlword(S::switched_on, G::ready_to_switch_on, 0x0007).transition, 6);
  EXPECT_EQ(next_controlword(S::switched_on, G::switch_on_disabled, 0x0007).transition, 10);
  EXPECT_EQ(next_controlword(S::ready_to_switch_on, G::switch_on_disabled, 0x0006).transition, 7);
  EXPECT_EQ(next_controlword(S::unknown, G::operation_enabled, 0x1234).controlword, 0x1234);
}

}  // namespace
}  // namespace cfik::hal::canopen
