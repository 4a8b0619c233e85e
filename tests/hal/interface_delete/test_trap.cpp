// Heap-free builds (CFIK_HAL_NO_HEAP 1, as the cortex-m7 toolchain sets it): the HAL interfaces'
// operator delete traps instead of calling the global one (cfik_hal/interface_delete.hpp), so
// deleting a backend through an interface, which such a build must never do, stops the program
// rather than touching a heap. A binary of its own: mixing this setting with the hosted one in
// one program would break the one-definition rule.
#define CFIK_HAL_NO_HEAP 1

#include <gtest/gtest.h>

#include <new>

#include "cfik_hal/joint_bus.hpp"
#include "null_bus.hpp"

namespace cfik::hal {
namespace {

using test::NullBus;

TEST(InterfaceDeleteDeathTest, DeletingThroughTheInterfaceTraps) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // The test's own heap (on the target nothing would be). The delete runs only in the death
  // test's child; the parent destroys the bus and frees the storage without a delete.
  void* storage = ::operator new(sizeof(NullBus));
  JointBus* bus = new (storage) NullBus;
  EXPECT_DEATH(delete bus, "");
  bus->~JointBus();
  ::operator delete(storage);
}

TEST(InterfaceDelete, ABusOnTheStackNeedsNoOperatorDelete) {
  NullBus bus;  // the way a heap-free firmware holds it: destroyed, never deleted
  EXPECT_EQ(bus.state(), LifecycleState::unconfigured);
}

}  // namespace
}  // namespace cfik::hal
