# cfik CANopen bus for Baxter's right arm: 7 CiA 402 drives in cyclic synchronous position
# mode on one interface (docs/can-bus.md). The limits are the model's
# (model_gen/models/baxter_right.yaml); counts per radian are a 2^18-count joint-side encoder
# (41721.5 counts/rad) with some joints mounted reversed and offset, so the mapping is exercised.
interface: vcan0
cycle_period_us: 20000        # 50 Hz: SYNC period; generous for the emulated VM
sync_counter: false
tpdo_timeout_cycles: 10       # cycles without a TPDO before a joint is in timeout
heartbeat:
  producer_ms: 100            # drives (0x1017)
  consumer_timeout_ms: 2000   # master (0x1016); large for the 5-20x slower VM
pdo_mapping:                  # cfik's fixed CSP mapping, checked on load
  rpdo: [0x6040, 0x607A]      # controlword, target position
  tpdo: [0x6041, 0x6064]      # statusword, position actual
sim:
  lag_ms: 20                  # cfik_drive_sim: first-order following lag
joints:
  - {name: right_s0, node_id: 1, counts_per_rad: 41721.5, direction: 1, zero_offset_counts: 0,
     min_rad: -1.70167993878, max_rad: 1.70167993878, max_velocity_rad_s: 1.5}
  - {name: right_s1, node_id: 2, counts_per_rad: 41721.5, direction: -1, zero_offset_counts: 100000,
     min_rad: -2.147, max_rad: 1.047, max_velocity_rad_s: 1.5}
  - {name: right_e0, node_id: 3, counts_per_rad: 41721.5, direction: 1, zero_offset_counts: -250000,
     min_rad: -3.05417993878, max_rad: 3.05417993878, max_velocity_rad_s: 1.5}
  - {name: right_e1, node_id: 4, counts_per_rad: 41721.5, direction: -1, zero_offset_counts: 0,
     min_rad: -0.05, max_rad: 2.618, max_velocity_rad_s: 1.5}
  - {name: right_w0, node_id: 5, counts_per_rad: 20860.75, direction: 1, zero_offset_counts: 12345,
     min_rad: -3.059, max_rad: 3.059, max_velocity_rad_s: 4.0}
  - {name: right_w1, node_id: 6, counts_per_rad: 20860.75, direction: 1, zero_offset_counts: 0,
     min_rad: -1.57079632679, max_rad: 2.094, max_velocity_rad_s: 4.0}
  - {name: right_w2, node_id: 7, counts_per_rad: 20860.75, direction: -1, zero_offset_counts: -54321,
     min_rad: -3.059, max_rad: 3.059, max_velocity_rad_s: 4.0}
