# TEST MODEL. Baxter right arm in modified (proximal, Craig) DH: per joint, `a` and `alpha` are
# a_(i-1), alpha_(i-1). Same frame 0 and joint angles as model_gen/models/baxter_right.yaml; the link frames
# differ (frame i sits on joint axis i), so the only sphere is a dummy. Exists to test that the end-effector
# FK of the modified convention agrees with the standard one (hand frame).
name: baxter_right_modified
kind: arm
description: "Baxter right arm, modified DH (test of the modified convention; EE must equal baxter_right's hand)"
sources:
  U: "RethinkRobotics/baxter_common, baxter_description/urdf/baxter_base/baxter_base.urdf.xacro (= deprecated baxter_description/urdf/baxter.urdf)"
  HW: "Rethink SDK wiki, Hardware Specifications, http://sdk.rethinkrobotics.com/wiki/Hardware_Specifications (joint ranges)"
  E: "RethinkRobotics/baxter_common, rethink_ee_description/urdf/electric_gripper/rethink_electric_gripper.xacro and fingers/extended_narrow.xacro"
  R: "/work/shared/facts/robots.md (compiled and numerically checked from the sources above)"
convention: modified
base:
  xyz: [0.064027, -0.259027, 0.129626]
  rpy: [0, 0, -0.7854]
  source: "U; robots.md §1.2 [computed]"
joints:
  - name: right_s0
    a: 0
    alpha: 0
    d: 0.27035
    offset: 0
    min: -1.70167993878
    max: 1.70167993878
    vmax: 1.5
    source: "DH: equivalent modified DH, robots.md §1.3 [computed, 4e-16]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_s1
    a: 0.069
    alpha: "-pi/2"
    d: 0
    offset: "pi/2"
    min: -2.147
    max: 1.047
    vmax: 1.5
    source: "DH: equivalent modified DH, robots.md §1.3 [computed, 4e-16]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_e0
    a: 0
    alpha: "pi/2"
    d: 0.36442
    offset: 0
    min: -3.05417993878
    max: 3.05417993878
    vmax: 1.5
    source: "DH: equivalent modified DH, robots.md §1.3 [computed, 4e-16]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_e1
    a: 0.069
    alpha: "-pi/2"
    d: 0
    offset: 0
    min: -0.05
    max: 2.618
    vmax: 1.5
    source: "DH: equivalent modified DH, robots.md §1.3 [computed, 4e-16]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_w0
    a: 0
    alpha: "pi/2"
    d: 0.37429
    offset: 0
    min: -3.059
    max: 3.059
    vmax: 4.0
    source: "DH: equivalent modified DH, robots.md §1.3 [computed, 4e-16]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_w1
    a: 0.010
    alpha: "-pi/2"
    d: 0
    offset: 0
    min: -1.57079632679
    max: 2.094
    vmax: 4.0
    source: "DH: equivalent modified DH, robots.md §1.3 [computed, 4e-16]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
  - name: right_w2
    a: 0
    alpha: "pi/2"
    d: 0
    offset: 0
    min: -3.059
    max: 3.059
    vmax: 4.0
    source: "DH: equivalent modified DH, robots.md §1.3 [computed, 4e-16]; limits: U = HW, robots.md §1.4; vmax: U, robots.md §1.4"
tool: hand
tools:
  hand: {xyz: [0, 0, 0.229525], rpy: [0, 0, 0], source: "U; robots.md §1.3 (modified DH: tool Tz(0.229525) to the right_hand frame) [computed]"}
sphere_sets:
  ee_only:
    source: "dummy sphere for the test model (not a collision model)"
    spheres:
      - {name: ee, link: 7, centre: [0, 0, 0], radius: 0.05}
