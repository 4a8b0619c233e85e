# Scenario B of the paper (Figs. 11-12): Baxter's two arms share the table. The right arm (CFIK)
# moves three boxes; the left arm (plain closed-loop IK, as in the paper) crosses the right
# arm's workspace on its own path, blind to it. Plain IK alone (CFIK off) collides.
name: paper_b_dual_arm
description: "Baxter's right arm moves three boxes while the left arm (plain IK) crosses its workspace."
rate_hz: 100
duration_s: 26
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
      - {t: 2.0, xyz: [0.72, -0.45, 0.32], rpy: [3.14159265, 0.0, 2.86]}   # above box 1
      - {t: 3.0, xyz: [0.72, -0.45, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 4.0, xyz: [0.72, -0.45, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 7.0, xyz: [0.70, -0.08, 0.32], rpy: [3.14159265, 0.0, 2.86]}   # above place 1
      - {t: 8.0, xyz: [0.70, -0.08, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 9.0, xyz: [0.70, -0.08, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 12.0, xyz: [0.80, -0.50, 0.32], rpy: [3.14159265, 0.0, 2.86]}  # above box 2
      - {t: 13.0, xyz: [0.80, -0.50, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 14.0, xyz: [0.80, -0.50, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 17.0, xyz: [0.78, -0.10, 0.32], rpy: [3.14159265, 0.0, 2.86]}  # above place 2
      - {t: 18.0, xyz: [0.78, -0.10, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 19.0, xyz: [0.78, -0.10, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 21.0, xyz: [0.62, -0.55, 0.32], rpy: [3.14159265, 0.0, 2.86]}  # above box 3
      - {t: 22.0, xyz: [0.62, -0.55, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 23.0, xyz: [0.62, -0.55, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 25.5, xyz: [0.60, -0.25, 0.25], rpy: [3.14159265, 0.0, 2.86]}  # place box 3
  - name: left
    model: baxter_left
    mode: plain
    avoidance_set: arm_gripper
    clearance_set: dense_gripper
    start_q: [0.30, -0.90, -1.10, 1.80, 0.60, 1.10, -0.50]
    path:
      - {t: 0.0, q: [0.30, -0.90, -1.10, 1.80, 0.60, 1.10, -0.50]}
      - {t: 4.0, q: [0.30, -0.90, -1.10, 1.80, 0.60, 1.10, -0.50]}
      - {t: 8.0, xyz: [0.76, 0.0, 0.30], rpy: [3.14159265, 0.0, -2.86]}   # reaches across
      - {t: 10.0, xyz: [0.80, -0.06, 0.28], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 14.0, xyz: [0.72, 0.35, 0.30], rpy: [3.14159265, 0.0, -2.86]}   # back to its side
      - {t: 16.0, xyz: [0.68, 0.05, 0.28], rpy: [3.14159265, 0.0, -2.86]}
      - {t: 19.0, xyz: [0.76, -0.03, 0.30], rpy: [3.14159265, 0.0, -2.86]}  # and across again
      - {t: 21.5, xyz: [0.72, 0.35, 0.30], rpy: [3.14159265, 0.0, -2.86]}   # back on its side
      - {t: 24.5, q: [0.30, -0.90, -1.10, 1.80, 0.60, 1.10, -0.50]}
static:
  boxes:
    - {name: table, pose: {xyz: [0.90, 0.0, -0.25]}, half_extents: [0.30, 0.70, 0.20]}
  bodies:
    - {name: baxter, model: baxter_body, set: all, ignore_arm_links_upto: 2}
