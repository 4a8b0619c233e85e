// Hosted builds (CFIK_HAL_NO_HEAP 0): deleting a backend through a HAL interface frees it with the
// global sized operator delete and the size of the dynamic type (cfik_hal/interface_delete.hpp),
// as std::unique_ptr<JointBus> in the tools needs.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

#include "cfik_hal/can_transport.hpp"
#include "cfik_hal/clock.hpp"
#include "cfik_hal/joint_bus.hpp"
#include "null_bus.hpp"

namespace {
std::size_t g_sized_deletes = 0;
std::size_t g_last_size = 0;
}  // namespace

// Replaced global allocation functions: malloc / free, recording the sized deletes.
void* operator new(std::size_t n) {
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t n) noexcept {
  ++g_sized_deletes;
  g_last_size = n;
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace cfik::hal {
namespace {

static_assert(CFIK_HAL_NO_HEAP == 0, "this test is of the hosted build");

class Transport final : public CanTransport {
 public:
  char padding[300] = {};
  SendStatus send(const CanFrame&) override { return SendStatus::ok; }
  ReceiveStatus receive(CanFrame*) override { return ReceiveStatus::none; }
};

class Stopwatch final : public Clock {
 public:
  std::uint64_t ticks[9] = {};
  std::uint64_t now_us() noexcept override { return 0; }
  void sleep_until_us(std::uint64_t) noexcept override {}
};

template <class Interface, class Derived>
void expect_deleted_with_its_size() {
#ifndef __cpp_sized_deallocation
  GTEST_SKIP() << "no sized deallocation in this compiler's mode: the interface forwards to the unsized delete";
#endif
  const std::size_t before = g_sized_deletes;
  std::unique_ptr<Interface> p = std::make_unique<Derived>();
  p.reset();
  EXPECT_EQ(g_sized_deletes, before + 1);
  EXPECT_EQ(g_last_size, sizeof(Derived));
  EXPECT_GT(sizeof(Derived), sizeof(Interface));
}

TEST(InterfaceDelete, AJointBusIsFreedWithTheSizeOfItsBackend) { expect_deleted_with_its_size<JointBus, test::NullBus>(); }
TEST(InterfaceDelete, ACanTransportIsFreedWithTheSizeOfItsBackend) { expect_deleted_with_its_size<CanTransport, Transport>(); }
TEST(InterfaceDelete, AClockIsFreedWithTheSizeOfItsBackend) { expect_deleted_with_its_size<Clock, Stopwatch>(); }

}  // namespace
}  // namespace cfik::hal
