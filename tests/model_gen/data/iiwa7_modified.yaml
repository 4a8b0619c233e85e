# TEST MODEL. KUKA LBR iiwa 7 R800 in modified (proximal, Craig) DH: per joint, `a` and `alpha` are
# a_(i-1), alpha_(i-1). Same frame 0 and joint angles as model_gen/models/iiwa7.yaml; the link frames differ
# (frame i sits on joint axis i), so the only sphere is a dummy. Exists to test that the end-effector FK
# of the modified convention agrees with the standard one.
name: iiwa7_modified
kind: arm
description: "iiwa 7 R800, modified DH (test of the modified convention; EE must equal iiwa7's flange)"
sources:
  I7: "IFL-CAMP/iiwa_stack iiwa7 URDF, as copied in NVlabs/curobo src/curobo/content/assets/robot/iiwa_allegro_description/iiwa.urdf (before commit 457b658)"
  L7: "lbr-stack/lbr_fri_ros2_stack, lbr_description/urdf/iiwa7/iiwa7_description.urdf.xacro and iiwa7/joint_limits.yaml"
  L14: "lbr-stack/lbr_fri_ros2_stack, lbr_description/urdf/iiwa14/joint_limits.yaml"
  D: "RobotLocomotion/drake, manipulation/models/iiwa_description (iiwa14 URDFs incl. iiwa14_spheres_dense_collision.urdf, iiwa7 SDF), manipulation/kuka_iiwa/iiwa_constants.cc; KUKA spec 'LBR iiwa 7 R800, LBR iiwa 14 R820 Specification' §4.3.2"
  R: "/work/shared/facts/robots.md (compiled and numerically checked from the sources above)"
convention: modified
base: {xyz: [0, 0, 0], rpy: [0, 0, 0], source: "robots.md §2.2 (frame 0 = robot base)"}
joints:
  - name: iiwa_joint_1
    a: 0
    alpha: 0
    d: 0.340
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 1.710422666954443
    source: "DH: equivalent modified DH, robots.md §2.2 [computed, 2e-16]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 98 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_2
    a: 0
    alpha: "-pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 1.710422666954443
    source: "DH: equivalent modified DH, robots.md §2.2 [computed, 2e-16]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 98 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_3
    a: 0
    alpha: "pi/2"
    d: 0.400
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 1.7453292519943295
    source: "DH: equivalent modified DH, robots.md §2.2 [computed, 2e-16]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 100 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_4
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 2.2689280275926285
    source: "DH: equivalent modified DH, robots.md §2.2 [computed, 2e-16]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 130 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_5
    a: 0
    alpha: "-pi/2"
    d: 0.400
    offset: 0
    min: -2.9670597283903604
    max: 2.9670597283903604
    vmax: 2.443460952792061
    source: "DH: equivalent modified DH, robots.md §2.2 [computed, 2e-16]; limits: +-170 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 140 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_6
    a: 0
    alpha: "-pi/2"
    d: 0
    offset: 0
    min: -2.0943951023931953
    max: 2.0943951023931953
    vmax: 3.141592653589793
    source: "DH: equivalent modified DH, robots.md §2.2 [computed, 2e-16]; limits: +-120 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 180 deg/s (L7), robots.md §2.3"
  - name: iiwa_joint_7
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -3.0543261909900767
    max: 3.0543261909900767
    vmax: 3.141592653589793
    source: "DH: equivalent modified DH, robots.md §2.2 [computed, 2e-16]; limits: +-175 deg (KUKA; L7, L14, D, I7), robots.md §2.3; vmax: 180 deg/s (L7), robots.md §2.3"
tool: flange
tools:
  flange: {xyz: [0, 0, 0.126], rpy: [0, 0, 0], source: "robots.md §2.2 (modified DH: tool Tz(0.126) = 0.081 + 0.045 to the flange) [computed]"}
sphere_sets:
  ee_only:
    source: "dummy sphere for the test model (not a collision model)"
    spheres:
      - {name: ee, link: 7, centre: [0, 0, 0], radius: 0.05}
