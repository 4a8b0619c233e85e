#include "cfik_hal/canopen/cia402_drive.hpp"

namespace cfik::hal::canopen {

DeviceCommand decode_controlword(std::uint16_t controlword, std::uint16_t prev_controlword) noexcept {
  const bool reset_now = (controlword & cw::kFaultReset) != 0u;
  const bool reset_before = (prev_controlword & cw::kFaultReset) != 0u;
  if (reset_now) return reset_before ? DeviceCommand::none : DeviceCommand::fault_reset;
  if ((controlword & 0x0002u) == 0u) return DeviceCommand::disable_voltage;
  if ((controlword & 0x0006u) == 0x0002u) return DeviceCommand::quick_stop;
  if ((controlword & 0x0007u) == 0x0006u) return DeviceCommand::shutdown;
  if ((controlword & 0x000Fu) == 0x0007u) return DeviceCommand::switch_on;
  return DeviceCommand::enable_operation;  // the only pattern left: xxxx 1111
}

DriveTransition drive_apply(Cia402State state, std::uint16_t controlword,
                            std::uint16_t prev_controlword) noexcept {
  using S = Cia402State;
  using C = DeviceCommand;
  const C c = decode_controlword(controlword, prev_controlword);
  switch (state) {
    case S::not_ready_to_switch_on:
      return {S::switch_on_disabled, 1};
    case S::fault_reaction_active:
      return {S::fault, 14};
    case S::fault:
      if (c == C::fault_reset) return {S::switch_on_disabled, 15};
      break;
    case S::switch_on_disabled:
      if (c == C::shutdown) return {S::ready_to_switch_on, 2};
      break;
    case S::ready_to_switch_on:
      if (c == C::switch_on || c == C::enable_operation) return {S::switched_on, 3};
      if (c == C::disable_voltage || c == C::quick_stop) return {S::switch_on_disabled, 7};
      break;
    case S::switched_on:
      if (c == C::enable_operation) return {S::operation_enabled, 4};
      if (c == C::shutdown) return {S::ready_to_switch_on, 6};
      if (c == C::disable_voltage || c == C::quick_stop) return {S::switch_on_disabled, 10};
      break;
    case S::operation_enabled:
      if (c == C::switch_on) return {S::switched_on, 5};
      if (c == C::shutdown) return {S::ready_to_switch_on, 8};
      if (c == C::disable_voltage) return {S::switch_on_disabled, 9};
      if (c == C::quick_stop) return {S::quick_stop_active, 11};
      break;
    case S::quick_stop_active:
      if (c == C::disable_voltage) return {S::switch_on_disabled, 12};
      if (c == C::enable_operation) return {S::operation_enabled, 16};
      break;
    case S::unknown:
      break;
  }
  return {state, 0};
}

}  // namespace cfik::hal::canopen
