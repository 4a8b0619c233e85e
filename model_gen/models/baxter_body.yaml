# Rethink Baxter torso and head as static collision spheres, in the torso (= URDF `base`) frame, the same
# frame B as the baxter_right / baxter_left arm models.
name: baxter_body
kind: body
description: "Baxter torso + head static collision spheres (torso frame)"
sources:
  U: "RethinkRobotics/baxter_common, baxter_description/urdf/baxter_base/baxter_base.urdf.xacro (collision_head_link_1/2; meshes/torso/base_link_collision.STL)"
  R: "/work/shared/facts/robots.md (compiled and numerically checked from the source above)"
frame: torso
sphere_sets:
  head:
    source: "U (collision_head_link_1/2 spheres); robots.md §3.2(d)"
    spheres:
      - {name: head_1, centre: [0.04, -0.04, 0.75], radius: 0.22}
      - {name: head_2, centre: [0.04, 0.04, 0.75], radius: 0.22}
  torso:
    # 15 spheres covering meshes/torso/base_link_collision.STL, worst excess -5.6 mm.
    source: "U (torso collision mesh); robots.md §3.2(d) [computed]"
    spheres:
      - {name: torso_01, centre: [-0.070, -0.178, 0.008], radius: 0.145}
      - {name: torso_02, centre: [-0.061, 0.160, 0.010], radius: 0.155}
      - {name: torso_03, centre: [-0.135, 0.115, 0.472], radius: 0.135}
      - {name: torso_04, centre: [0.156, -0.004, 0.195], radius: 0.140}
      - {name: torso_05, centre: [-0.094, -0.179, 0.428], radius: 0.125}
      - {name: torso_06, centre: [0.074, -0.229, 0.130], radius: 0.140}
      - {name: torso_07, centre: [-0.051, 0.119, 0.186], radius: 0.075}
      - {name: torso_08, centre: [0.058, 0.000, 0.795], radius: 0.125}
      - {name: torso_09, centre: [-0.096, -0.142, 0.149], radius: 0.135}
      - {name: torso_10, centre: [0.084, 0.228, 0.127], radius: 0.145}
      - {name: torso_11, centre: [0.067, -0.009, -0.038], radius: 0.145}
      - {name: torso_12, centre: [-0.013, 0.000, 0.599], radius: 0.165}
      - {name: torso_13, centre: [-0.102, 0.187, 0.259], radius: 0.110}
      - {name: torso_14, centre: [-0.168, -0.002, 0.009], radius: 0.090}
      - {name: torso_15, centre: [-0.187, -0.102, 0.527], radius: 0.115}
  all:
    source: "robots.md §3.2(d)"
    include: [torso, head]
