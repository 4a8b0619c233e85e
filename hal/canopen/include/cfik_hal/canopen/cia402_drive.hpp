// CiA 402 drive state machine, drive side, as pure functions: which device control command a
// controlword carries and where it takes a drive. Written from the standard's tables
// independently of the master side (cia402.hpp); the simulated drive node is built on it and
// the master's state-machine tests drive it.
#pragma once

#include <cstdint>

#include "cfik_hal/canopen/cia402.hpp"

namespace cfik::hal::canopen {

/// The device control commands of CiA 402 (controlword bits 0-3 and 7).
enum class DeviceCommand : std::uint8_t {
  none,              ///< bit 7 held high without an edge: no command
  disable_voltage,   ///< xxxx xx0x
  quick_stop,        ///< xxxx x01x
  shutdown,          ///< xxxx x110
  switch_on,         ///< xxxx 0111 (also "disable operation")
  enable_operation,  ///< xxxx 1111 ("switch on + enable operation")
  fault_reset,       ///< bit 7 rising edge (0 -> 1), bits 0-3 don't care
};

/// Decodes a controlword, given the previous one for the bit-7 edge. Real-time safe: yes.
DeviceCommand decode_controlword(std::uint16_t controlword, std::uint16_t prev_controlword) noexcept;

struct DriveTransition {
  Cia402State state;       ///< the state after the command
  std::uint8_t transition; ///< the standard's number, 0 = none
};

/// A drive in `state` receiving `controlword`: the automatic transitions 1 (not ready ->
/// switch on disabled) and 14 (fault reaction -> fault) happen regardless of the command;
/// otherwise the command decides (2..12, 15, 16). "Switch on + enable operation" in ready to
/// switch on is modelled as transition 3 only (some drives chain 4 at once; a master must
/// cope with both). Unknown stays unknown. Real-time safe: yes.
DriveTransition drive_apply(Cia402State state, std::uint16_t controlword,
                            std::uint16_t prev_controlword) noexcept;

/// A fault occurs (transition 13) in any state. Real-time safe: yes.
constexpr DriveTransition drive_fault_occurs() noexcept {
  return {Cia402State::fault_reaction_active, 13};
}

}  // namespace cfik::hal::canopen
