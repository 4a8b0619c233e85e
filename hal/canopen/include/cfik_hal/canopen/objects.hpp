// Object dictionary indices (CiA 301 communication, CiA 402 drive profile) and the values
// cfik uses with them. Names, not magic numbers, everywhere in the master and the tests.
#pragma once

#include <cstdint>

namespace cfik::hal::canopen {

namespace od {
// CiA 301 communication profile area.
inline constexpr std::uint16_t kDeviceType = 0x1000;
inline constexpr std::uint16_t kErrorRegister = 0x1001;               // u8, also in EMCY byte 2
inline constexpr std::uint16_t kCobIdSync = 0x1005;
inline constexpr std::uint16_t kCommunicationCyclePeriod = 0x1006;    // u32, SYNC period in us
inline constexpr std::uint16_t kConsumerHeartbeatTime = 0x1016;       // sub n: node << 16 | ms
inline constexpr std::uint16_t kProducerHeartbeatTime = 0x1017;       // u16, ms
inline constexpr std::uint16_t kIdentity = 0x1018;
inline constexpr std::uint16_t kRpdoCommunicationBase = 0x1400;       // + (PDO number - 1)
inline constexpr std::uint16_t kRpdoMappingBase = 0x1600;
inline constexpr std::uint16_t kTpdoCommunicationBase = 0x1800;
inline constexpr std::uint16_t kTpdoMappingBase = 0x1A00;

// CiA 402 drive profile.
inline constexpr std::uint16_t kErrorCode = 0x603F;                   // u16
inline constexpr std::uint16_t kControlword = 0x6040;                 // u16
inline constexpr std::uint16_t kStatusword = 0x6041;                  // u16
inline constexpr std::uint16_t kQuickStopOptionCode = 0x605A;         // i16
inline constexpr std::uint16_t kModesOfOperation = 0x6060;            // i8
inline constexpr std::uint16_t kModesOfOperationDisplay = 0x6061;     // i8
inline constexpr std::uint16_t kPositionActualValue = 0x6064;         // i32, counts
inline constexpr std::uint16_t kVelocityActualValue = 0x606C;         // i32, counts/s
inline constexpr std::uint16_t kTorqueActualValue = 0x6077;           // i16, per mille
inline constexpr std::uint16_t kTargetPosition = 0x607A;              // i32, counts
inline constexpr std::uint16_t kInterpolationTimePeriod = 0x60C2;     // sub1 value, sub2 10^x s
inline constexpr std::uint16_t kTargetVelocity = 0x60FF;              // i32, counts/s
}  // namespace od

/// Values of 0x6060 modes of operation (i8).
enum class OperationMode : std::int8_t {
  profile_position = 1,
  profile_velocity = 3,
  profile_torque = 4,
  homing = 6,
  interpolated_position = 7,
  cyclic_synchronous_position = 8,  // CSP: what cfik uses
  cyclic_synchronous_velocity = 9,
  cyclic_synchronous_torque = 10,
};
inline constexpr std::int8_t kModeCsp = static_cast<std::int8_t>(OperationMode::cyclic_synchronous_position);

/// PDO transmission type (sub 2 of 0x1400.. / 0x1800..): 1 = synchronous, every SYNC.
inline constexpr std::uint8_t kPdoTransmissionSynchronous = 1;

/// A PDO mapping entry (0x1600.. / 0x1A00.. sub n): index << 16 | sub << 8 | bit length.
/// Real-time safe: yes.
constexpr std::uint32_t pdo_mapping_entry(std::uint16_t index, std::uint8_t sub,
                                          std::uint8_t bits) noexcept {
  return (static_cast<std::uint32_t>(index) << 16) | (static_cast<std::uint32_t>(sub) << 8) | bits;
}

/// cfik's CSP mapping: RPDO = {controlword u16, target position i32},
/// TPDO = {statusword u16, position actual i32}; both 6 bytes, transmission type 1.
inline constexpr std::uint32_t kMapControlword = pdo_mapping_entry(od::kControlword, 0, 16);
inline constexpr std::uint32_t kMapTargetPosition = pdo_mapping_entry(od::kTargetPosition, 0, 32);
inline constexpr std::uint32_t kMapStatusword = pdo_mapping_entry(od::kStatusword, 0, 16);
inline constexpr std::uint32_t kMapPositionActual = pdo_mapping_entry(od::kPositionActualValue, 0, 32);

}  // namespace cfik::hal::canopen
