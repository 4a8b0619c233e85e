# Rethink Baxter, right arm: standard (distal) DH, frame 0 = the right_s0 joint frame, B = torso.
# All numbers from /work/shared/facts/robots.md (section 1 and 3.2), which derives them from the URDF (U).
# Frame 7 is the URDF `right_hand` frame (incl. orientation); q is exactly the SDK/ROS joint angle.
name: baxter_right
kind: arm
description: "Rethink Baxter right arm (7 DOF), base frame B = torso (= URDF `base`), end-effector = right_hand"
sources:
  U: "RethinkRobotics/baxter_common, baxter_description/urdf/baxter_base/baxter_base.urdf.xacro (= deprecated baxter_description/urdf/baxter.urdf)"
  HW: "Rethink SDK wiki, Hardware Specifications, http://sdk.rethinkrobotics.com/wiki/Hardware_Specifications (joint ranges)"
  E: "RethinkRobotics/baxter_common, rethink_ee_description/urdf/electric_gripper/rethink_electric_gripper.xacro and fingers/extended_narrow.xacro"
  R: "/work/shared/facts/robots.md (compiled and numerically checked from the sources above)"
convention: standard
base:
  # T_torso_0 = right_torso_arm_mount (0.024645, -0.219645, 0.118588, yaw -0.7854)
  #             * right_s0 origin (0.055695, 0, 0.011038). 0.7854 is the URDF literal (not exactly pi/4).
  xyz: [0.064027, -0.259027, 0.129626]
  rpy: [0, 0, -0.7854]
  source: "U; robots.md §1.2 [computed]"
joints:
  - name: right_s0
    a: 0.069
    alpha: "-pi/2"
    d: 0.27035
    offset: 0
    min: -1.70167993878
    max: 1.70167993878
    vmax: 1.5
    source: "DH: U, robots.md §1.3 [computed] (d = s1 origin z 0.27035, a = s1 origin x 0.069 (U)); limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_s1
    a: 0
    alpha: "pi/2"
    d: 0
    offset: "pi/2"
    min: -2.147
    max: 1.047
    vmax: 1.5
    source: "DH: U, robots.md §1.3 [computed] (theta offset +pi/2 (U)); limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_e0
    a: 0.069
    alpha: "-pi/2"
    d: 0.36442
    offset: 0
    min: -3.05417993878
    max: 3.05417993878
    vmax: 1.5
    source: "DH: U, robots.md §1.3 [computed] (d = 0.102 (e0) + 0.26242 (e1 z), a = e1 x 0.069 (U)); limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_e1
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -0.05
    max: 2.618
    vmax: 1.5
    source: "DH: U, robots.md §1.3 [computed]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_w0
    a: 0.010
    alpha: "-pi/2"
    d: 0.37429
    offset: 0
    min: -3.059
    max: 3.059
    vmax: 4.0
    source: "DH: U, robots.md §1.3 [computed] (d = 0.10359 (w0) + 0.2707 (w1 z), a = w1 x 0.01 (U)); limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_w1
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -1.57079632679
    max: 2.094
    vmax: 4.0
    source: "DH: U, robots.md §1.3 [computed]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_w2
    a: 0
    alpha: 0
    d: 0.229525
    offset: 0
    min: -3.059
    max: 3.059
    vmax: 4.0
    source: "DH: U, robots.md §1.3 [computed] (d = 0.115975 (w2) + 0.11355 (*_hand joint) (U)); limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
tool: hand   # the FK check values of robots.md §1.6 are for the hand frame
tools:
  hand: {xyz: [0, 0, 0], rpy: [0, 0, 0], source: "U; robots.md §1.3, §1.5 (frame 7 = right_hand)"}
  no_gripper: {xyz: [0, 0, 0.025], rpy: [0, 0, 0], source: "U (legacy baxter.urdf right_gripper, no gripper); robots.md §1.5"}
  electric_gripper: {xyz: [0, 0, 0.1577], rpy: [0, 0, 0], source: "E (gripper_base 0.025 + extended_narrow finger 0.1127 + 0.02); robots.md §1.5"}
points:
  shoulder: {link: 1, at: [0, 0, 0], source: "robots.md §1.3 (origin of frames 1/2: S1 axis meets E0 axis)"}
  elbow: {link: 3, at: [0, 0, 0], source: "robots.md §1.3 (origin of frames 3/4: E1 centre, on the W0 axis)"}
  wrist: {link: 5, at: [0, 0, 0], source: "robots.md §1.3 (origin of frames 5/6: W1 centre, on the W2 axis)"}
sphere_sets:
  compact:
    # Links 2-7 plus hand; deliberately excludes link 1 (S0 column) and any gripper. Worst excess -5.2 mm.
    source: "robots.md §3.2(a) [computed] (cover of the U visual STL meshes + hand collision cylinder)"
    spheres:
      - {name: S1, link: 2, centre: [0, 0, 0], radius: 0.125}          # shoulder: S1 centre
      - {name: S2, link: 3, centre: [-0.069, 0.180, 0], radius: 0.170} # upper arm, on the E0 axis
      - {name: S3, link: 4, centre: [0, 0, 0], radius: 0.170}          # elbow: E1 centre
      - {name: S4, link: 5, centre: [-0.010, 0.100, 0], radius: 0.165} # forearm, on the W0 axis
      - {name: S5, link: 7, centre: [0, 0, -0.140], radius: 0.180}     # wrist + hand, on the W2 axis
  gripper:
    # Envelope of the electric gripper with extended_narrow fingers (to z7 = 0.1577). Worst excess -9 mm.
    source: "E; robots.md §3.2(b) [computed]"
    spheres:
      - {name: G1, link: 7, centre: [0, 0, 0.037], radius: 0.075}
      - {name: G2, link: 7, centre: [0, 0, 0.125], radius: 0.070}
  compact_gripper:
    source: "robots.md §3.2(a)+(b)"
    include: [compact, gripper]
  arm_gripper:
    source: "compact_gripper without S1: the shoulder sphere touches Baxter's own torso spheres by construction (the arm is mounted there), so this is the set an arm avoids the robot's body with"
    include: [compact_gripper]
    exclude: [S1]
  dense:
    # 29 spheres, r <= 0.10, links 1-7 plus hand. Worst excess -4.8 mm over 400 configurations.
    source: "robots.md §3.2(c) [computed] (cover of the U visual STL meshes + hand collision cylinder)"
    spheres:
      - {name: d01, link: 1, centre: [-0.003, -0.006, -0.059], radius: 0.095}
      - {name: d02, link: 1, centre: [-0.069, 0.194, 0.000], radius: 0.095}
      - {name: d03, link: 1, centre: [0.024, 0.009, 0.056], radius: 0.090}
      - {name: d04, link: 1, centre: [-0.097, 0.047, 0.002], radius: 0.095}
      - {name: d05, link: 1, centre: [-0.075, 0.121, -0.091], radius: 0.095}
      - {name: d06, link: 1, centre: [-0.075, 0.123, 0.090], radius: 0.095}
      - {name: d07, link: 1, centre: [0.039, -0.056, -0.124], radius: 0.050}
      - {name: d08, link: 1, centre: [0.008, -0.055, 0.085], radius: 0.080}
      - {name: d09, link: 1, centre: [-0.143, 0.169, -0.001], radius: 0.085}
      - {name: d10, link: 1, centre: [-0.095, -0.001, -0.001], radius: 0.090}
      - {name: d11, link: 2, centre: [0.029, -0.040, 0.108], radius: 0.075}
      - {name: d12, link: 2, centre: [0.020, -0.031, -0.026], radius: 0.100}
      - {name: d13, link: 2, centre: [0.000, 0.068, 0.016], radius: 0.100}
      - {name: d14, link: 2, centre: [-0.016, -0.090, 0.021], radius: 0.095}
      - {name: d15, link: 2, centre: [-0.011, 0.015, 0.112], radius: 0.095}
      - {name: d16, link: 3, centre: [-0.090, 0.020, 0.000], radius: 0.095}
      - {name: d17, link: 3, centre: [-0.071, 0.192, 0.000], radius: 0.100}
      - {name: d18, link: 3, centre: [-0.003, -0.002, 0.000], radius: 0.080}
      - {name: d19, link: 3, centre: [-0.082, 0.106, 0.000], radius: 0.100}
      - {name: d20, link: 4, centre: [0.001, 0.060, 0.000], radius: 0.080}
      - {name: d21, link: 4, centre: [0.000, -0.059, 0.001], radius: 0.080}
      - {name: d22, link: 4, centre: [0.000, 0.000, 0.076], radius: 0.080}
      - {name: d23, link: 5, centre: [-0.013, 0.134, 0.000], radius: 0.100}
      - {name: d24, link: 5, centre: [-0.011, 0.232, 0.000], radius: 0.095}
      - {name: d25, link: 5, centre: [-0.014, 0.018, -0.015], radius: 0.085}
      - {name: d26, link: 6, centre: [0.000, -0.046, 0.013], radius: 0.085}
      - {name: d27, link: 6, centre: [-0.006, 0.001, 0.113], radius: 0.090}
      - {name: d28, link: 6, centre: [-0.001, 0.055, 0.014], radius: 0.085}
      - {name: d29, link: 7, centre: [0.000, 0.000, -0.019], radius: 0.075}
  dense_gripper:
    source: "robots.md §3.2(b)+(c)"
    include: [dense, gripper]
