# The VM's own self-test: vcan0 exists and a cansend -> candump round trip works. Label vcan:
# it runs inside tools/vcan-vm (or on a host with vcan), and fails (never skips) without CAN.
add_test(NAME vcan_vm_selftest COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh vcan0)
set_tests_properties(vcan_vm_selftest PROPERTIES LABELS vcan TIMEOUT 120)
