# KUKA LBR iiwa 7 R800: standard (distal) DH, frame 0 = robot base (mounting flange, z up), frame 7 = media flange.
# All numbers from /work/shared/facts/robots.md (sections 2 and 3.3). q is exactly the KUKA/URDF joint angle
# (note: MATLAB models with alternating alpha negate q4; do not mix).
name: iiwa7
kind: arm
description: "KUKA LBR iiwa 7 R800 (7 DOF), base frame B = link 0, end-effector = media flange (= I7 iiwa_link_ee)"
sources:
  I7: "IFL-CAMP/iiwa_stack iiwa7 URDF, as copied in NVlabs/curobo src/curobo/content/assets/robot/iiwa_allegro_description/iiwa.urdf (before commit 457b658)"
  L7: "lbr-stack/lbr_fri_ros2_stack, lbr_description/urdf/iiwa7/iiwa7_description.urdf.xacro and iiwa7/joint_limits.yaml"
  L14: "lbr-stack/lbr_fri_ros2_stack, lbr_description/urdf/iiwa14/joint_limits.yaml"
  D: "RobotLocomotion/drake, manipulation/models/iiwa_description (iiwa14 URDFs incl. iiwa14_spheres_dense_collision.urdf, iiwa7 SDF), manipulation/kuka_iiwa/iiwa_constants.cc; KUKA spec 'LBR iiwa 7 R800, LBR iiwa 14 R820 Specification' §4.3.2"
  R: "/work/shared/facts/robots.md (compiled and numerically checked from the sources above)"
convention: standard
base: {xyz: [0, 0, 0], rpy: [0, 0, 0], source: "robots.md §2.2 (frame 0 = robot base)"}
joints:
  - name: iiwa_joint_1
    a: 0
    alpha: "-pi/2"
    d: 0.340
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 1.710422666954443
    source: "DH: I7 (d1 = 0.15+0.19, d3 = 0.21+0.19, d5 = 0.21+0.19, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 98 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_2
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 1.710422666954443
    source: "DH: I7 (d1 = 0.15+0.19, d3 = 0.21+0.19, d5 = 0.21+0.19, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 98 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_3
    a: 0
    alpha: "pi/2"
    d: 0.400
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 1.7453292519943295
    source: "DH: I7 (d1 = 0.15+0.19, d3 = 0.21+0.19, d5 = 0.21+0.19, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 100 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_4
    a: 0
    alpha: "-pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 2.2689280275926285
    source: "DH: I7 (d1 = 0.15+0.19, d3 = 0.21+0.19, d5 = 0.21+0.19, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 130 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_5
    a: 0
    alpha: "-pi/2"
    d: 0.400
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 2.443460952792061
    source: "DH: I7 (d1 = 0.15+0.19, d3 = 0.21+0.19, d5 = 0.21+0.19, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 140 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_6
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 3.141592653589793
    source: "DH: I7 (d1 = 0.15+0.19, d3 = 0.21+0.19, d5 = 0.21+0.19, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 180 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_7
    a: 0
    alpha: 0
    d: 0.126
    offset: 0
    min: -3.0543261909900767
    max: 3.0543261909900767
    vmax: 3.141592653589793
    source: "DH: I7 (d1 = 0.15+0.19, d3 = 0.21+0.19, d5 = 0.21+0.19, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-175 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 180 deg/s (L7), robots.md §2.3"
tool: flange
tools:
  flange: {xyz: [0, 0, 0], rpy: [0, 0, 0], source: "robots.md §2.2 (frame 7 is the media flange = I7/D iiwa_link_ee)"}
points:
  shoulder: {link: 1, at: [0, 0, 0], source: "robots.md §2.2 (frame 1/2 origin, z = d1)"}
  elbow: {link: 3, at: [0, 0, 0], source: "robots.md §2.2 (frame 3/4 origin)"}
  wrist: {link: 5, at: [0, 0, 0], source: "robots.md §2.2 (frame 5/6 origin, spherical wrist)"}
sphere_sets:
  compact:
    # Every link incl. base link 0 and flange link 7. Worst excess -5.3 mm.
    source: "robots.md §3.3(a) [computed] (cover of cuRobo's iiwa7 collision meshes, I7)"
    spheres:
      - {name: B, link: 0, centre: [0, 0, 0.080], radius: 0.155}   # links 0, 1 (on J1 axis)
      - {name: S, link: 1, centre: [0, 0, 0], radius: 0.160}       # links 0-3 (shoulder point)
      - {name: U, link: 2, centre: [0, 0, 0.220], radius: 0.125}   # links 2, 3 (on J3 axis)
      - {name: E, link: 3, centre: [0, 0, 0], radius: 0.135}       # links 2-5 (elbow point)
      - {name: F, link: 4, centre: [0, 0, 0.180], radius: 0.135}   # links 4, 5 (on J5 axis)
      - {name: W, link: 5, centre: [0, 0, 0], radius: 0.140}       # links 4-7 (wrist point)
      - {name: T, link: 6, centre: [0, 0, 0.140], radius: 0.055}   # links 6, 7 (on J7 axis); add a tool sphere beyond 0.126
  dense:
    # 20 spheres, r <= 0.09 except the static base (0.135 / 0.11). Worst excess -5.1 mm.
    source: "robots.md §3.3(b) [computed] (cover of cuRobo's iiwa7 collision meshes, I7)"
    spheres:
      - {name: d01, link: 0, centre: [-0.027, 0.000, 0.073], radius: 0.135}
      - {name: d02, link: 0, centre: [0.000, -0.001, 0.004], radius: 0.110}
      - {name: d03, link: 1, centre: [-0.001, 0.161, -0.004], radius: 0.085}
      - {name: d04, link: 1, centre: [0.000, 0.076, -0.042], radius: 0.085}
      - {name: d05, link: 1, centre: [0.000, 0.007, -0.042], radius: 0.085}
      - {name: d06, link: 2, centre: [0.000, 0.038, 0.000], radius: 0.085}
      - {name: d07, link: 2, centre: [0.000, 0.063, 0.068], radius: 0.080}
      - {name: d08, link: 2, centre: [0.000, 0.000, 0.145], radius: 0.085}
      - {name: d09, link: 3, centre: [0.001, -0.151, 0.000], radius: 0.085}
      - {name: d10, link: 3, centre: [0.000, -0.058, -0.034], radius: 0.090}
      - {name: d11, link: 3, centre: [0.000, 0.026, -0.046], radius: 0.090}
      - {name: d12, link: 4, centre: [0.000, -0.039, -0.001], radius: 0.085}
      - {name: d13, link: 4, centre: [0.000, -0.053, 0.065], radius: 0.080}
      - {name: d14, link: 4, centre: [0.001, -0.004, 0.149], radius: 0.090}
      - {name: d15, link: 5, centre: [0.000, -0.016, -0.073], radius: 0.070}
      - {name: d16, link: 5, centre: [0.001, 0.085, -0.044], radius: 0.080}
      - {name: d17, link: 5, centre: [0.000, 0.158, 0.000], radius: 0.085}
      - {name: d18, link: 6, centre: [-0.001, -0.009, 0.033], radius: 0.085}
      - {name: d19, link: 6, centre: [0.001, -0.007, -0.024], radius: 0.085}
      - {name: d20, link: 7, centre: [0.004, 0.002, -0.023], radius: 0.070}
