# KUKA LBR iiwa 14 R820: standard (distal) DH, frame 0 = robot base (mounting flange, z up), frame 7 = media flange.
# All numbers from /work/shared/facts/robots.md (sections 2 and 3.4). Same joint signs as iiwa7.
# Only a `dense` sphere set: robots.md has no fitted compact set for the 14 R820, and scaling the iiwa7
# compact layout would be unsourced.
name: iiwa14
kind: arm
description: "KUKA LBR iiwa 14 R820 (7 DOF), base frame B = link 0, end-effector = media flange (= D iiwa_link_ee)"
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
    d: 0.360
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 1.4835298641951802
    source: "DH: D iiwa14 URDF (d1 = 0.1575+0.2025, d3 = 0.2045+0.2155, d5 = 0.1845+0.2155, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 85 deg/s (D (KUKA spec §4.3.2), L14), robots.md §2.3"
  - name: iiwa_joint_2
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 1.4835298641951802
    source: "DH: D iiwa14 URDF (d1 = 0.1575+0.2025, d3 = 0.2045+0.2155, d5 = 0.1845+0.2155, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 85 deg/s (D (KUKA spec §4.3.2), L14), robots.md §2.3"
  - name: iiwa_joint_3
    a: 0
    alpha: "pi/2"
    d: 0.420
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 1.7453292519943295
    source: "DH: D iiwa14 URDF (d1 = 0.1575+0.2025, d3 = 0.2045+0.2155, d5 = 0.1845+0.2155, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 100 deg/s (D (KUKA spec §4.3.2), L14), robots.md §2.3"
  - name: iiwa_joint_4
    a: 0
    alpha: "-pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 1.3089969389957472
    source: "DH: D iiwa14 URDF (d1 = 0.1575+0.2025, d3 = 0.2045+0.2155, d5 = 0.1845+0.2155, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 75 deg/s (D (KUKA spec §4.3.2), L14), robots.md §2.3"
  - name: iiwa_joint_5
    a: 0
    alpha: "-pi/2"
    d: 0.400
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 2.2689280275926285
    source: "DH: D iiwa14 URDF (d1 = 0.1575+0.2025, d3 = 0.2045+0.2155, d5 = 0.1845+0.2155, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 130 deg/s (D (KUKA spec §4.3.2), L14), robots.md §2.3"
  - name: iiwa_joint_6
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 2.356194490192345
    source: "DH: D iiwa14 URDF (d1 = 0.1575+0.2025, d3 = 0.2045+0.2155, d5 = 0.1845+0.2155, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 135 deg/s (D (KUKA spec §4.3.2), L14), robots.md §2.3"
  - name: iiwa_joint_7
    a: 0
    alpha: 0
    d: 0.126
    offset: 0
    min: -3.0543261909900767
    max: 3.0543261909900767
    vmax: 2.356194490192345
    source: "DH: D iiwa14 URDF (d1 = 0.1575+0.2025, d3 = 0.2045+0.2155, d5 = 0.1845+0.2155, d7 = 0.081+0.045), robots.md §2.2 [computed]; limits: +-175 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 135 deg/s (D (KUKA spec §4.3.2), L14), robots.md §2.3"
tool: flange
tools:
  flange: {xyz: [0, 0, 0], rpy: [0, 0, 0], source: "robots.md §2.2 (frame 7 is the media flange = D iiwa_link_ee)"}
points:
  shoulder: {link: 1, at: [0, 0, 0], source: "robots.md §2.2 (frame 1/2 origin, z = d1)"}
  elbow: {link: 3, at: [0, 0, 0], source: "robots.md §2.2 (frame 3/4 origin)"}
  wrist: {link: 5, at: [0, 0, 0], source: "robots.md §2.2 (frame 5/6 origin, spherical wrist)"}
sphere_sets:
  dense:
    # Drake's hand-made dense set converted to the DH frames; every "+-" entry of robots.md is expanded
    # into two spheres (suffix p = +, m = -). Names: l<link>_<entry>[p|m]. Reproduced as published.
    source: "D (iiwa14_spheres_dense_collision.urdf); robots.md §3.4 [computed; not re-verified against meshes]"
    spheres:
      - {name: l0_1, link: 0, centre: [0, 0, 0.03], radius: 0.12}
      - {name: l0_2, link: 0, centre: [-0.08, 0, 0.103], radius: 0.08}
      - {name: l0_3, link: 0, centre: [-0.08, 0, 0.04], radius: 0.08}
      - {name: l0_4, link: 0, centre: [0, 0, 0.14], radius: 0.10}
      - {name: l1_1, link: 1, centre: [0, 0.203, 0], radius: 0.08}
      - {name: l1_2p, link: 1, centre: [0.01, 0.16, -0.025], radius: 0.075}
      - {name: l1_2m, link: 1, centre: [-0.01, 0.16, -0.025], radius: 0.075}
      - {name: l1_3p, link: 1, centre: [0.01, 0.10, -0.045], radius: 0.07}
      - {name: l1_3m, link: 1, centre: [-0.01, 0.10, -0.045], radius: 0.07}
      - {name: l2_1, link: 2, centre: [0, -0.01, 0], radius: 0.095}
      - {name: l2_2, link: 2, centre: [0, 0.045, 0], radius: 0.09}
      - {name: l2_3p, link: 2, centre: [0.01, 0.054, 0.04], radius: 0.07}
      - {name: l2_3m, link: 2, centre: [-0.01, 0.054, 0.04], radius: 0.07}
      - {name: l2_4p, link: 2, centre: [0.01, 0.04, 0.09], radius: 0.065}
      - {name: l2_4m, link: 2, centre: [-0.01, 0.04, 0.09], radius: 0.065}
      - {name: l2_5p, link: 2, centre: [0.01, 0.02, 0.13], radius: 0.065}
      - {name: l2_5m, link: 2, centre: [-0.01, 0.02, 0.13], radius: 0.065}
      - {name: l2_6, link: 2, centre: [0, 0, 0.18], radius: 0.075}
      - {name: l3_1, link: 3, centre: [0, -0.18, 0], radius: 0.075}
      - {name: l3_2p, link: 3, centre: [0.01, -0.13, -0.023], radius: 0.06}
      - {name: l3_2m, link: 3, centre: [-0.01, -0.13, -0.023], radius: 0.06}
      - {name: l3_3p, link: 3, centre: [0.01, -0.09, -0.048], radius: 0.055}
      - {name: l3_3m, link: 3, centre: [-0.01, -0.09, -0.048], radius: 0.055}
      - {name: l3_4p, link: 3, centre: [0.01, -0.04, -0.056], radius: 0.06}
      - {name: l3_4m, link: 3, centre: [-0.01, -0.04, -0.056], radius: 0.06}
      - {name: l3_5, link: 3, centre: [0, 0, -0.045], radius: 0.075}
      - {name: l3_6, link: 3, centre: [0, 0, 0], radius: 0.075}
      - {name: l4_1, link: 4, centre: [0, -0.046, 0.01], radius: 0.078}
      - {name: l4_2p, link: 4, centre: [0.01, -0.052, 0.06], radius: 0.06}
      - {name: l4_2m, link: 4, centre: [-0.01, -0.052, 0.06], radius: 0.06}
      - {name: l4_3p, link: 4, centre: [0.01, -0.034, 0.12], radius: 0.065}
      - {name: l4_3m, link: 4, centre: [-0.01, -0.034, 0.12], radius: 0.065}
      - {name: l4_4, link: 4, centre: [0, 0, 0.184], radius: 0.075}
      - {name: l5_1, link: 5, centre: [0, 0.182, 0], radius: 0.075}
      - {name: l5_2p, link: 5, centre: [0.012, 0.14, -0.031], radius: 0.05}
      - {name: l5_2m, link: 5, centre: [-0.012, 0.14, -0.031], radius: 0.05}
      - {name: l5_3p, link: 5, centre: [0.012, 0.10, -0.06], radius: 0.04}
      - {name: l5_3m, link: 5, centre: [-0.012, 0.10, -0.06], radius: 0.04}
      - {name: l5_4p, link: 5, centre: [0.01, 0.05, -0.065], radius: 0.04}
      - {name: l5_4m, link: 5, centre: [-0.01, 0.05, -0.065], radius: 0.04}
      - {name: l5_5p, link: 5, centre: [0.012, 0.03, -0.065], radius: 0.035}
      - {name: l5_5m, link: 5, centre: [-0.012, 0.03, -0.065], radius: 0.035}
      - {name: l6_1, link: 6, centre: [0, -0.059, 0], radius: 0.055}
      - {name: l6_2, link: 6, centre: [0, 0.011, -0.03], radius: 0.065}
      - {name: l6_3, link: 6, centre: [0, 0, 0], radius: 0.08}
      - {name: l7_1, link: 7, centre: [0, 0, -0.044], radius: 0.06}
