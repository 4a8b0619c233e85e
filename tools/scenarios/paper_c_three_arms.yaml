# Scenario C of the paper (Figs. 13-14): Baxter's two arms (both CFIK) and a KUKA LBR iiwa 7
# (plain closed-loop IK, as in the paper) facing them across the table. The iiwa reaches into
# the space both Baxter arms work in. Plain IK alone (CFIK off) collides.
name: paper_c_three_arms
description: "Baxter's two arms (CFIK) and a KUKA iiwa (plain IK) share the table."
rate_hz: 100
duration_s: 24
solver: {tau_s: 2.0, gamma: 0.5, margin_m: 0.02}
arms:
  - name: right
    model: baxter_right
    mode: cfik
    avoidance_set: arm_gripper
    clearance_set: dense_gripper
    start_q: [-0.30, -0.90, 1.10, 1.80, -0.60, 1.10, 0.50]
    path:
      - {t: 0.0, q: [-0.30, -0.90, 1.10, 1.80, -0.60, 1.10, 0.50]}
      - {t: 2.0, xyz: [0.70, -0.45, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 3.0, xyz: [0.70, -0.45, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 4.0, xyz: [0.70, -0.45, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 8.0, xyz: [0.78, -0.18, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 9.0, xyz: [0.78, -0.18, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 10.0, xyz: [0.78, -0.18, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 14.0, xyz: [0.75, -0.50, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 15.0, xyz: [0.75, -0.50, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 16.0, xyz: [0.75, -0.50, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 20.0, xyz: [0.72, -0.20, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 23.0, q: [-0.30, -0.90, 1.10, 1.80, -0.60, 1.10, 0.50]}
  - name: left
    model: baxter_left
    mode: cfik
    avoidance_set: arm_gripper
    clearance_set: dense_gripper
    start_q: [0.30, -0.90, -1.10, 1.80, 0.60, 1.10, -0.50]
    path:
      - {t: 0.0, q: [0.30, -0.90, -1.10, 1.80, 0.60, 1.10, -0.50]}
      - {t: 2.0, xyz: [0.70, 0.45, 0.32], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 3.0, xyz: [0.70, 0.45, 0.19], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 4.0, xyz: [0.70, 0.45, 0.32], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 8.0, xyz: [0.78, 0.18, 0.32], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 9.0, xyz: [0.78, 0.18, 0.19], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 10.0, xyz: [0.78, 0.18, 0.32], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 14.0, xyz: [0.75, 0.50, 0.32], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 15.0, xyz: [0.75, 0.50, 0.19], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 16.0, xyz: [0.75, 0.50, 0.32], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 20.0, xyz: [0.72, 0.20, 0.32], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 23.0, q: [0.30, -0.90, -1.10, 1.80, 0.60, 1.10, -0.50]}
  - name: iiwa
    model: iiwa7
    mode: plain
    avoidance_set: compact
    clearance_set: dense
    base: {xyz: [1.50, 0.0, -0.05], rpy: [0.0, 0.0, 3.14159265]}   # facing Baxter across the table
    start_q: [0.0, 0.3, 0.0, -1.2, 0.0, 0.9, 0.0]
    path:
      - {t: 0.0, q: [0.0, 0.3, 0.0, -1.2, 0.0, 0.9, 0.0]}
      - {t: 3.0, q: [0.0, 0.3, 0.0, -1.2, 0.0, 0.9, 0.0]}
      - {t: 8.0, xyz: [0.78, -0.15, 0.25], rpy: [3.14159265, 0.7416, 0.0]}   # into the right arm's area
      - {t: 11.0, xyz: [0.80, 0.0, 0.25], rpy: [3.14159265, 0.7416, 0.0]}
      - {t: 15.0, xyz: [0.78, 0.18, 0.25], rpy: [3.14159265, 0.7416, 0.0]}   # into the left arm's area
      - {t: 20.0, q: [0.0, 0.3, 0.0, -1.2, 0.0, 0.9, 0.0]}
static:
  boxes:
    - {name: table, pose: {xyz: [0.95, 0.0, -0.25]}, half_extents: [0.35, 0.75, 0.20]}
  bodies:
    - {name: baxter, model: baxter_body, set: all, ignore_arm_links_upto: 2, ignore_arms: [right, left]}
