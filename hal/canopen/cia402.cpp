#include "cfik_hal/canopen/cia402.hpp"

namespace cfik::hal::canopen {

Cia402State decode_statusword(std::uint16_t statusword) noexcept {
  for (const StatuswordPattern& row : kStatuswordTable) {
    if ((statusword & row.mask) == row.value) return row.state;
  }
  return Cia402State::unknown;
}

std::uint16_t encode_statusword(Cia402State state) noexcept {
  for (const StatuswordPattern& row : kStatuswordTable) {
    if (row.state == state) return row.value;
  }
  return 0xFFFF;
}

namespace {

// The enable ladder: switch on disabled < ready to switch on < switched on < operation enabled.
int rank(Cia402State s) noexcept {
  switch (s) {
    case Cia402State::switch_on_disabled:
      return 0;
    case Cia402State::ready_to_switch_on:
      return 1;
    case Cia402State::switched_on:
      return 2;
    case Cia402State::operation_enabled:
      return 3;
    default:
      return -1;
  }
}

int rank(Cia402Goal g) noexcept {
  switch (g) {
    case Cia402Goal::switch_on_disabled:
      return 0;
    case Cia402Goal::ready_to_switch_on:
      return 1;
    case Cia402Goal::switched_on:
      return 2;
    case Cia402Goal::operation_enabled:
      return 3;
    case Cia402Goal::quick_stop:
      return -1;
  }
  return -1;
}

// The command that keeps a drive where it is on the ladder.
constexpr std::uint16_t kHold[] = {cw::kDisableVoltage, cw::kShutdown, cw::kSwitchOnCmd,
                                   cw::kEnableOperationCmd};

ControlwordStep ladder_step(int from, int to) noexcept {
  if (from == to) return {kHold[from], 0};
  if (from < to) {  // one rung up
    switch (from) {
      case 0:
        return {cw::kShutdown, 2};
      case 1:
        return {cw::kSwitchOnCmd, 3};
      default:
        return {cw::kEnableOperationCmd, 4};
    }
  }
  // Down: the standard has a direct transition from every rung to every lower one.
  if (from == 3) {
    if (to == 2) return {cw::kDisableOperation, 5};
    if (to == 1) return {cw::kShutdown, 8};
    return {cw::kDisableVoltage, 9};
  }
  if (from == 2) {
    if (to == 1) return {cw::kShutdown, 6};
    return {cw::kDisableVoltage, 10};
  }
  return {cw::kDisableVoltage, 7};  // ready to switch on -> switch on disabled
}

ControlwordStep quick_stop_step(Cia402State state) noexcept {
  switch (state) {
    case Cia402State::operation_enabled:
      return {cw::kQuickStopCmd, 11};
    case Cia402State::switched_on:
      return {cw::kQuickStopCmd, 10};
    case Cia402State::ready_to_switch_on:
      return {cw::kQuickStopCmd, 7};
    default:
      return {cw::kQuickStopCmd, 0};
  }
}

}  // namespace

ControlwordStep next_controlword(Cia402State state, Cia402Goal goal,
                                 std::uint16_t prev_controlword) noexcept {
  switch (state) {
    case Cia402State::unknown:
      return {prev_controlword, 0};
    case Cia402State::not_ready_to_switch_on:  // waits for 1
    case Cia402State::fault_reaction_active:   // waits for 14; bit 7 low prepares the reset edge
      return {cw::kDisableVoltage, 0};
    case Cia402State::fault:
      if (rank(goal) <= 0) return {cw::kDisableVoltage, 0};
      if ((prev_controlword & cw::kFaultReset) != 0u) return {cw::kDisableVoltage, 0};
      return {cw::kFaultResetCmd, 15};
    case Cia402State::quick_stop_active:
      if (goal == Cia402Goal::quick_stop) return {cw::kQuickStopCmd, 0};
      return {cw::kDisableVoltage, 12};
    default:
      break;
  }
  if (goal == Cia402Goal::quick_stop) return quick_stop_step(state);
  return ladder_step(rank(state), rank(goal));
}

bool goal_reached(Cia402State state, Cia402Goal goal) noexcept {
  switch (goal) {
    case Cia402Goal::operation_enabled:
      return state == Cia402State::operation_enabled;
    case Cia402Goal::switched_on:
      return state == Cia402State::switched_on;
    case Cia402Goal::ready_to_switch_on:
      return state == Cia402State::ready_to_switch_on;
    case Cia402Goal::switch_on_disabled:
      return state == Cia402State::switch_on_disabled;
    case Cia402Goal::quick_stop:
      return state == Cia402State::quick_stop_active || state == Cia402State::switch_on_disabled;
  }
  return false;
}

const char* to_string(Cia402State state) noexcept {
  switch (state) {
    case Cia402State::not_ready_to_switch_on:
      return "not_ready_to_switch_on";
    case Cia402State::switch_on_disabled:
      return "switch_on_disabled";
    case Cia402State::ready_to_switch_on:
      return "ready_to_switch_on";
    case Cia402State::switched_on:
      return "switched_on";
    case Cia402State::operation_enabled:
      return "operation_enabled";
    case Cia402State::quick_stop_active:
      return "quick_stop_active";
    case Cia402State::fault_reaction_active:
      return "fault_reaction_active";
    case Cia402State::fault:
      return "fault";
    case Cia402State::unknown:
      return "unknown";
  }
  return "?";
}

}  // namespace cfik::hal::canopen
