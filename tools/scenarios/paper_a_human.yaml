# Scenario A of the paper (Section 6.1, Figs. 8-10): a person walks toward Baxter's right arm and
# away again while the arm picks and places boxes. World frame W = Baxter's torso frame.
# Layout: a pick table on the arm's right (y <= -0.66) and a place table in front of the torso
# (y >= 0), with a 0.66 m walkway between them; the arm carries each box across the walkway and
# the person walks down it, stands at the arm and walks back out. People stay on free floor
# (never inside a table or the robot; cfik_run notes it, cfik_sweep redraws such draws).
# Plain IK (CFIK off) tracks its path exactly and hits the person.
name: paper_a_human
description: "A person walks down the walkway between two tables toward Baxter's right arm and back while it carries boxes across the walkway."
rate_hz: 100
duration_s: 27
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
      - {t: 1.5, xyz: [0.60, -0.70, 0.32], rpy: [3.14159265, 0.0, 2.86]}   # above box 1
      - {t: 2.5, xyz: [0.60, -0.70, 0.19], rpy: [3.14159265, 0.0, 2.86]}   # grasp box 1
      - {t: 3.5, xyz: [0.60, -0.70, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 8.0, xyz: [0.62, 0.10, 0.32], rpy: [3.14159265, 0.0, 2.86]}    # above place 1
      - {t: 9.0, xyz: [0.62, 0.10, 0.19], rpy: [3.14159265, 0.0, 2.86]}    # put box 1 down
      - {t: 10.0, xyz: [0.62, 0.10, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 14.5, xyz: [0.66, -0.68, 0.32], rpy: [3.14159265, 0.0, 2.86]}  # above box 2
      - {t: 15.5, xyz: [0.66, -0.68, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 16.5, xyz: [0.66, -0.68, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 21.0, xyz: [0.55, 0.08, 0.32], rpy: [3.14159265, 0.0, 2.86]}   # above place 2
      - {t: 22.0, xyz: [0.55, 0.08, 0.19], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 23.0, xyz: [0.55, 0.08, 0.32], rpy: [3.14159265, 0.0, 2.86]}
      - {t: 26.0, q: [-0.30, -0.90, 1.10, 1.80, -0.60, 1.10, 0.50]}
# cfik_sweep: along the walkway the person may stop 0.15 m closer to the robot or 0.3 m further;
# across it only the few cm the walkway leaves (draws into a table are redrawn anyway).
sweep: {dx_m: [-0.15, 0.3], dy_m: [-0.06, 0.06], speed: [0.6, 1.6], shift_s: [-1.5, 1.5], scale: [0.9, 1.1]}
humans:
  - name: person
    avoidance_set: detailed
    clearance_set: detailed
    floor_z: -0.93
    path:
      - {t: 0.0, x: 2.80, y: -0.33, theta: 3.14159265}
      - {t: 8.0, x: 0.95, y: -0.33, theta: 3.14159265}   # walks down the walkway toward the arm
      - {t: 10.0, x: 0.85, y: -0.33, theta: 3.14159265}   # steps up to the arm
      - {t: 12.5, x: 0.85, y: -0.33, theta: 3.14159265}  # stands
      - {t: 13.5, x: 0.90, y: -0.33, theta: 0.0}         # turns round
      - {t: 21.0, x: 2.80, y: -0.33, theta: 0.0}         # walks away
static:
  boxes:
    - {name: pick_table, pose: {xyz: [0.70, -0.88, -0.25]}, half_extents: [0.22, 0.22, 0.20]}
    - {name: place_table, pose: {xyz: [0.70, 0.22, -0.25]}, half_extents: [0.22, 0.22, 0.20]}
  bodies:
    - {name: baxter, model: baxter_body, set: all, ignore_arm_links_upto: 2}
