// SocketCAN without a CAN-capable kernel: open() fails cleanly with a clear status, the
// closed transport refuses to send and receive, nothing crashes. Where AF_CAN exists the
// kernel-specific test skips with a message (vcan tests cover the open transport).
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "cfik_hal/socketcan/socketcan_transport.hpp"

namespace cfik::hal {
namespace {

bool kernel_has_af_can() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, 1 /* CAN_RAW */);
  if (fd >= 0) {
    ::close(fd);
    return true;
  }
  return errno != EAFNOSUPPORT && errno != EPROTONOSUPPORT;
}

SocketCanConfig config(const char* interface) {
  SocketCanConfig c;
  c.interface = interface;
  c.filters[0] = {0x181, 0x7FF};
  c.filters[1] = {0x080, 0x780};  // every EMCY
  c.filter_count = 2;
  return c;
}

TEST(SocketCanUnavailable, OpenFailsCleanlyWithoutAfCan) {
  if (kernel_has_af_can()) {
    GTEST_SKIP() << "this kernel supports AF_CAN; the no-CAN failure path cannot be exercised "
                    "here (the vcan-labelled tests cover the open transport)";
  }
  SocketCanTransport t;
  EXPECT_EQ(t.open(config("vcan0")), OpenStatus::no_can_support);
  EXPECT_EQ(t.last_errno(), EAFNOSUPPORT);
  EXPECT_FALSE(t.is_open());
  EXPECT_EQ(t.native_handle(), -1);
  const std::string why = describe(OpenStatus::no_can_support);
  EXPECT_NE(why.find("AF_CAN"), std::string::npos) << why;
  // Repeated attempts fail the same way and leak nothing.
  for (int i = 0; i < 100; ++i) ASSERT_EQ(t.open(config("vcan0")), OpenStatus::no_can_support);
}

TEST(SocketCanUnavailable, MissingInterfaceFailsCleanlyOnAnyKernel) {
  SocketCanTransport t;
  const OpenStatus s = t.open(config("cfiknone0"));
  EXPECT_TRUE(s == OpenStatus::no_can_support || s == OpenStatus::no_such_interface)
      << describe(s) << " (errno " << t.last_errno() << ")";
  EXPECT_FALSE(t.is_open());
}

TEST(SocketCanUnavailable, InvalidConfigIsRejectedBeforeAnyOsCall) {
  SocketCanTransport t;
  EXPECT_EQ(t.open(config(nullptr)), OpenStatus::invalid_config);
  EXPECT_EQ(t.open(config("")), OpenStatus::invalid_config);
  EXPECT_EQ(t.open(config("sixteen_chars_xx")), OpenStatus::invalid_config);
  SocketCanConfig many = config("vcan0");
  many.filter_count = kMaxSocketCanFilters + 1;
  EXPECT_EQ(t.open(many), OpenStatus::invalid_config);
  SocketCanConfig bad_id = config("vcan0");
  bad_id.filters[1].id = 0x800;
  EXPECT_EQ(t.open(bad_id), OpenStatus::invalid_config);
  EXPECT_EQ(t.last_errno(), 0);
  EXPECT_FALSE(t.is_open());
}

TEST(SocketCanUnavailable, ClosedTransportRefusesTraffic) {
  SocketCanTransport t;
  CanFrame f;
  f.id = 0x080;
  EXPECT_EQ(t.send(f), SendStatus::error);
  EXPECT_EQ(t.receive(&f), ReceiveStatus::error);
  EXPECT_EQ(t.receive(nullptr), ReceiveStatus::error);
  EXPECT_EQ(t.stats().tx_errors, 1u);
  EXPECT_EQ(t.stats().rx_errors, 2u);
  t.close();  // closing a closed transport is fine
  EXPECT_FALSE(t.is_open());
}

TEST(SocketCanUnavailable, EveryStatusIsDescribed) {
  for (OpenStatus s : {OpenStatus::ok, OpenStatus::already_open, OpenStatus::invalid_config,
                       OpenStatus::no_can_support, OpenStatus::no_such_interface,
                       OpenStatus::interface_down, OpenStatus::permission_denied, OpenStatus::os_error}) {
    ASSERT_NE(describe(s), nullptr);
    EXPECT_GT(std::strlen(describe(s)), 1u);
  }
}

}  // namespace
}  // namespace cfik::hal
