// The SocketCAN backend's frame mapping, checked against Linux's own flag and mask constants
// (no CAN support needed): ids and flags both ways, error frames, the length clamp, the
// timestamp and the wrapping drop counter.
#include <gtest/gtest.h>

#include <linux/can.h>
#include <linux/can/error.h>

#include "frame_conversion.hpp"

namespace cfik::hal {
namespace {

using socketcan_detail::drops_since;
using socketcan_detail::from_linux;
using socketcan_detail::timestamp_us;
using socketcan_detail::to_linux;

TEST(SocketCanFrames, StandardExtendedAndRtrFramesRoundTrip) {
  const std::uint8_t d[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  CanFrame std_frame = make_can_frame(0x181, d, 4);
  can_frame cf = to_linux(std_frame);
  EXPECT_EQ(cf.can_id, 0x181u);
  EXPECT_EQ(cf.len, 4);
  EXPECT_EQ(cf.data[3], 4);
  EXPECT_EQ(cf.data[4], 0) << "bytes past len are not copied";

  CanFrame ext = make_can_frame(0x1ABCDEF0, d, 8);
  ext.extended = true;
  cf = to_linux(ext);
  EXPECT_EQ(cf.can_id, 0x1ABCDEF0u | CAN_EFF_FLAG);
  CanFrame back = from_linux(cf);
  EXPECT_TRUE(back.extended);
  EXPECT_FALSE(back.rtr);
  EXPECT_EQ(back.id, 0x1ABCDEF0u);
  EXPECT_EQ(back.len, 8);
  EXPECT_EQ(back.data[7], 8);

  CanFrame rtr = make_can_frame(0x701, nullptr, 0);
  rtr.rtr = true;
  rtr.len = 1;  // an RTR's DLC asks for one byte and carries none
  cf = to_linux(rtr);
  EXPECT_EQ(cf.can_id, 0x701u | CAN_RTR_FLAG);
  back = from_linux(cf);
  EXPECT_TRUE(back.rtr);
  EXPECT_FALSE(back.extended);
  EXPECT_EQ(back.id, 0x701u);
}

TEST(SocketCanFrames, ReceivedIdsAreMaskedToTheirWidth) {
  can_frame cf{};
  cf.can_id = 0x7FF | 0x1000;  // a standard id with a stray bit above 11
  EXPECT_EQ(from_linux(cf).id, 0x7FFu);
  cf.can_id = 0x1FFFFFFF | CAN_EFF_FLAG;
  EXPECT_EQ(from_linux(cf).id, 0x1FFFFFFFu);
}

TEST(SocketCanFrames, ErrorFramesKeepTheirClassBits) {
  can_frame cf{};
  cf.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF | CAN_ERR_CRTL;
  cf.len = 8;
  cf.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  const CanFrame f = from_linux(cf);
  EXPECT_TRUE(f.err);
  EXPECT_FALSE(f.extended);
  EXPECT_EQ(f.id, static_cast<std::uint32_t>(CAN_ERR_BUSOFF | CAN_ERR_CRTL));
  EXPECT_EQ(f.data[1], CAN_ERR_CRTL_TX_PASSIVE);
}

TEST(SocketCanFrames, CorruptLengthIsClampedToEight) {
  can_frame cf{};
  cf.can_id = 0x123;
  cf.len = 200;
  for (int i = 0; i < 8; ++i) cf.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  const CanFrame f = from_linux(cf);
  EXPECT_EQ(f.len, 8);
  EXPECT_EQ(f.data[7], 0xA7);
}

TEST(SocketCanFrames, TimestampAndDropCounter) {
  timeval tv{};
  tv.tv_sec = 1700000000;
  tv.tv_usec = 123456;
  EXPECT_EQ(timestamp_us(tv), 1700000000123456ull);
  EXPECT_EQ(drops_since(0, 0), 0u);
  EXPECT_EQ(drops_since(10, 25), 15u);
  EXPECT_EQ(drops_since(0xFFFFFFF0u, 5u), 21u) << "the kernel's 32-bit counter wraps";
}

}  // namespace
}  // namespace cfik::hal
