# Scenario A of the paper (Section 6.1, Figs. 8-10): a person walks toward and past Baxter's
# right arm while it picks and places boxes on a table. World frame W = Baxter's torso frame.
# The person's path crosses the arm's workspace, so plain IK (CFIK off) collides.
name: paper_a_human
description: "A person walks toward and past Baxter's right arm while it picks and places."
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
      - {t: 1.5, xyz: [0.70, -0.50, 0.32], rpy: [3.14159265, 0.0, 2.86]}   # above box 1
      - {t: 2.5, xyz: [0.70, -0.50, 0.19], rpy: [3.14159265, 0.0, 2.86]}   # grasp box 1
      - {t: 3.5, xyz: [0.70, -0.50, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 7.0, xyz: [0.78, -0.12, 0.32], rpy: [3.14159265, 0.0, 2.86]}   # above place 1
      - {t: 8.0, xyz: [0.78, -0.12, 0.19], rpy: [3.14159265, 0.0, 2.86]}   # put box 1 down
      - {t: 9.0, xyz: [0.78, -0.12, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 12.5, xyz: [0.80, -0.55, 0.32], rpy: [3.14159265, 0.0, 2.86]}  # above box 2
      - {t: 13.5, xyz: [0.80, -0.55, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 14.5, xyz: [0.80, -0.55, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 18.0, xyz: [0.66, -0.20, 0.32], rpy: [3.14159265, 0.0, 2.86]}  # above place 2
      - {t: 19.0, xyz: [0.66, -0.20, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 20.0, xyz: [0.66, -0.20, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 23.0, q: [-0.30, -0.90, 1.10, 1.80, -0.60, 1.10, 0.50]}
humans:
  - name: person
    avoidance_set: detailed
    clearance_set: detailed
    floor_z: -0.93
    path:
      - {t: 0.0, x: 2.60, y: -1.80, theta: 2.50}
      - {t: 7.0, x: 1.10, y: -0.75, theta: 2.50}    # walks toward the arm
      - {t: 9.0, x: 1.05, y: -0.55, theta: 1.57}    # turns to walk past it
      - {t: 15.0, x: 1.05, y: 0.90, theta: 1.57}
      - {t: 24.0, x: 2.20, y: 2.20, theta: 0.80}
static:
  boxes:
    - {name: table, pose: {xyz: [0.90, -0.20, -0.25]}, half_extents: [0.30, 0.60, 0.20]}
  bodies:
    - {name: baxter, model: baxter_body, set: all, ignore_arm_links_upto: 2}
