// CiA 402 drive state machine, master side, as pure functions over integers:
// statusword (0x6041) -> state, and the controlword (0x6040) that moves a drive one step
// toward a goal. The standard's transition numbers appear next to each command:
//
//   #   from                     to                       cause
//   0   start                    not ready to switch on   automatic (power on)
//   1   not ready to switch on   switch on disabled       automatic (initialised)
//   2   switch on disabled       ready to switch on       shutdown
//   3   ready to switch on       switched on              switch on
//   4   switched on              operation enabled        enable operation
//   5   operation enabled        switched on              disable operation
//   6   switched on              ready to switch on       shutdown
//   7   ready to switch on       switch on disabled       disable voltage / quick stop
//   8   operation enabled        ready to switch on       shutdown
//   9   operation enabled        switch on disabled       disable voltage
//   10  switched on              switch on disabled       disable voltage / quick stop
//   11  operation enabled        quick stop active        quick stop
//   12  quick stop active        switch on disabled       disable voltage (or quick stop done)
//   13  any                      fault reaction active    a fault occurs
//   14  fault reaction active    fault                    automatic (reaction done)
//   15  fault                    switch on disabled       fault reset (rising edge of bit 7)
//   16  quick stop active        operation enabled        enable operation (option code 5..8)
#pragma once

#include <cstdint>

namespace cfik::hal::canopen {

/// The eight CiA 402 states, plus `unknown` for the statusword bit patterns the table does
/// not define (they never match a state; the master treats them as a protocol error).
enum class Cia402State : std::uint8_t {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
  unknown,
};

/// Statusword bits (0x6041).
namespace sw {
inline constexpr std::uint16_t kReadyToSwitchOn = 1u << 0;
inline constexpr std::uint16_t kSwitchedOn = 1u << 1;
inline constexpr std::uint16_t kOperationEnabled = 1u << 2;
inline constexpr std::uint16_t kFault = 1u << 3;
inline constexpr std::uint16_t kVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kQuickStop = 1u << 5;  // 0 = quick stop active
inline constexpr std::uint16_t kSwitchOnDisabled = 1u << 6;
inline constexpr std::uint16_t kWarning = 1u << 7;
inline constexpr std::uint16_t kRemote = 1u << 9;
inline constexpr std::uint16_t kTargetReached = 1u << 10;
inline constexpr std::uint16_t kInternalLimitActive = 1u << 11;
inline constexpr std::uint16_t kFollowingError = 1u << 13;  // CSP: following error
}  // namespace sw

/// Controlword bits (0x6040) and the standard's device control commands (bits 0-3, 7).
namespace cw {
inline constexpr std::uint16_t kSwitchOn = 1u << 0;
inline constexpr std::uint16_t kEnableVoltage = 1u << 1;
inline constexpr std::uint16_t kQuickStop = 1u << 2;  // 0 = quick stop
inline constexpr std::uint16_t kEnableOperation = 1u << 3;
inline constexpr std::uint16_t kFaultReset = 1u << 7;  // acts on the rising edge
inline constexpr std::uint16_t kHalt = 1u << 8;

inline constexpr std::uint16_t kShutdown = 0x0006;          // transitions 2, 6, 8
inline constexpr std::uint16_t kSwitchOnCmd = 0x0007;       // transition 3
inline constexpr std::uint16_t kDisableOperation = 0x0007;  // transition 5
inline constexpr std::uint16_t kEnableOperationCmd = 0x000F;  // transitions 4, 16
inline constexpr std::uint16_t kDisableVoltage = 0x0000;    // transitions 7, 9, 10, 12
inline constexpr std::uint16_t kQuickStopCmd = 0x0002;      // transitions 7, 10, 11
inline constexpr std::uint16_t kFaultResetCmd = 0x0080;     // transition 15 (rising edge of bit 7)
}  // namespace cw

/// One row of the statusword table: state <=> (statusword & mask) == value.
struct StatuswordPattern {
  Cia402State state;
  std::uint16_t mask;
  std::uint16_t value;
};

/// The table of CiA 402 (bits 0-3, 5, 6; x = don't care):
///   not ready to switch on x0xx 0000, switch on disabled x1xx 0000, ready to switch on
///   x01x 0001, switched on x01x 0011, operation enabled x01x 0111, quick stop active
///   x00x 0111, fault reaction active x0xx 1111, fault x0xx 1000.
inline constexpr StatuswordPattern kStatuswordTable[] = {
    {Cia402State::not_ready_to_switch_on, 0x004F, 0x0000},
    {Cia402State::switch_on_disabled, 0x004F, 0x0040},
    {Cia402State::ready_to_switch_on, 0x006F, 0x0021},
    {Cia402State::switched_on, 0x006F, 0x0023},
    {Cia402State::operation_enabled, 0x006F, 0x0027},
    {Cia402State::quick_stop_active, 0x006F, 0x0007},
    {Cia402State::fault_reaction_active, 0x004F, 0x000F},
    {Cia402State::fault, 0x004F, 0x0008},
};

/// The state a statusword reports; unknown if it matches no row. Real-time safe: yes.
Cia402State decode_statusword(std::uint16_t statusword) noexcept;

/// The canonical statusword of a state (the row's value; what a simulated drive reports),
/// 0xFFFF for unknown (which decodes to unknown). Real-time safe: yes.
std::uint16_t encode_statusword(Cia402State state) noexcept;

/// Where the master wants a drive to be.
enum class Cia402Goal : std::uint8_t {
  operation_enabled,   ///< the drive follows targets (activate)
  switched_on,         ///< power stage on, not following (a short pause)
  ready_to_switch_on,  ///< power stage off, ready (deactivate)
  switch_on_disabled,  ///< fully disabled (cleanup)
  quick_stop,          ///< stop now; from operation enabled this is quick stop active
};

/// One step of the master: the controlword to send and the transition it requests
/// (the standard's number, 0 = no transition: waiting, already there, or preparing an edge).
struct ControlwordStep {
  std::uint16_t controlword;
  std::uint8_t transition;
};

/// The controlword that moves a drive in `state` one step toward `goal`. prev_controlword is
/// the last one sent: a fault reset needs a rising edge of bit 7, so when bit 7 was already
/// set the step first clears it. Rules:
/// - fault: reset (15) only if the goal is above switch on disabled; otherwise stay put.
/// - fault reaction active / not ready to switch on: wait (the drive moves on its own, 14 / 1).
/// - quick stop active: leave through disable voltage (12), unless the goal is quick_stop.
/// - unknown: repeat prev_controlword (no new command on an undefined statusword).
/// The result only ever has bits 0-3 and 7 set. Real-time safe: yes.
ControlwordStep next_controlword(Cia402State state, Cia402Goal goal,
                                 std::uint16_t prev_controlword) noexcept;

/// Whether the state is the goal's end state. Real-time safe: yes.
bool goal_reached(Cia402State state, Cia402Goal goal) noexcept;

/// The state's name (a static string). Real-time safe: yes.
const char* to_string(Cia402State state) noexcept;

}  // namespace cfik::hal::canopen
