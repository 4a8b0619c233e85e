# Stand-in human model (50th-percentile adult male, stature 1.75 m, standing, arms hanging), in the local
# frame H. Built from standard anthropometry (robots.md §4.2); sphere sets verified in robots.md §4.3
# against the cylinder / ellipse / head-ellipsoid / foot-box model, worst excess 0.0 mm.
# Side s = +1 is the person's left (+y_H), s = -1 the right. To scale to stature H', multiply every z and
# length by H'/1.75 (robots.md §4.3).
name: human
kind: body
description: "Human stand-in (Appendix B replacement): 50th-percentile male, 1.75 m, standing"
sources:
  A: "anthropometry as compiled in robots.md §4.2 (Pheasant's tables via CityU Online Anthropometry; Huston 2009; Drillis & Contini 1966 via Winter)"
  R: "/work/shared/facts/robots.md §4"
frame: H
placement: >-
  Frame H: origin on the floor midway between the feet, x_H forward (the way the person faces), y_H to the
  person's left, z_H up. For a planar pose (x_H, y_H, theta_H) in the world/robot frame whose floor is at
  height z_f: p_world = (x_H, y_H, z_f) + Rz(theta_H) * p_local; radii do not change. For Baxter, in its
  torso/base frame, z_f = -0.93 (Gazebo spawns base 0.93 m above the floor, baxter_simulator
  baxter_world.launch). Source: robots.md §4.1.
sphere_sets:
  detailed:
    # 38 spheres, margin 1 cm.
    source: "robots.md §4.3 (detailed, 38 spheres) [computed; verified]"
    spheres:
      - {name: head, centre: [0, 0, 1.630], radius: 0.12}
      - {name: neck, centre: [0, 0, 1.496], radius: 0.08}
      - {name: torso_l_1, centre: [0, 0.055, 1.012], radius: 0.165}
      - {name: torso_l_2, centre: [0, 0.055, 1.180], radius: 0.165}
      - {name: torso_l_3, centre: [0, 0.055, 1.348], radius: 0.165}
      - {name: torso_r_1, centre: [0, -0.055, 1.012], radius: 0.165}
      - {name: torso_r_2, centre: [0, -0.055, 1.180], radius: 0.165}
      - {name: torso_r_3, centre: [0, -0.055, 1.348], radius: 0.165}
      - {name: upper_arm_l_1, centre: [0, 0.18, 1.371], radius: 0.09}
      - {name: upper_arm_l_2, centre: [0, 0.18, 1.249], radius: 0.09}
      - {name: upper_arm_l_3, centre: [0, 0.18, 1.127], radius: 0.09}
      - {name: upper_arm_r_1, centre: [0, -0.18, 1.371], radius: 0.09}
      - {name: upper_arm_r_2, centre: [0, -0.18, 1.249], radius: 0.09}
      - {name: upper_arm_r_3, centre: [0, -0.18, 1.127], radius: 0.09}
      - {name: forearm_l_1, centre: [0, 0.18, 1.007], radius: 0.085}
      - {name: forearm_l_2, centre: [0, 0.18, 0.888], radius: 0.085}
      - {name: forearm_l_3, centre: [0, 0.18, 0.770], radius: 0.085}
      - {name: forearm_l_4, centre: [0, 0.18, 0.651], radius: 0.085}
      - {name: forearm_r_1, centre: [0, -0.18, 1.007], radius: 0.085}
      - {name: forearm_r_2, centre: [0, -0.18, 0.888], radius: 0.085}
      - {name: forearm_r_3, centre: [0, -0.18, 0.770], radius: 0.085}
      - {name: forearm_r_4, centre: [0, -0.18, 0.651], radius: 0.085}
      - {name: thigh_l_1, centre: [0, 0.09, 0.856], radius: 0.125}
      - {name: thigh_l_2, centre: [0, 0.09, 0.713], radius: 0.125}
      - {name: thigh_l_3, centre: [0, 0.09, 0.570], radius: 0.125}
      - {name: thigh_r_1, centre: [0, -0.09, 0.856], radius: 0.125}
      - {name: thigh_r_2, centre: [0, -0.09, 0.713], radius: 0.125}
      - {name: thigh_r_3, centre: [0, -0.09, 0.570], radius: 0.125}
      - {name: shank_l_1, centre: [0, 0.09, 0.427], radius: 0.105}
      - {name: shank_l_2, centre: [0, 0.09, 0.284], radius: 0.105}
      - {name: shank_l_3, centre: [0, 0.09, 0.140], radius: 0.105}
      - {name: shank_r_1, centre: [0, -0.09, 0.427], radius: 0.105}
      - {name: shank_r_2, centre: [0, -0.09, 0.284], radius: 0.105}
      - {name: shank_r_3, centre: [0, -0.09, 0.140], radius: 0.105}
      - {name: foot_l_heel, centre: [-0.005, 0.09, 0.035], radius: 0.10}
      - {name: foot_l_toe, centre: [0.130, 0.09, 0.035], radius: 0.10}
      - {name: foot_r_heel, centre: [-0.005, -0.09, 0.035], radius: 0.10}
      - {name: foot_r_toe, centre: [0.130, -0.09, 0.035], radius: 0.10}
  coarse:
    # 14 spheres, one per segment.
    source: "robots.md §4.3 (coarse, 14 spheres) [computed; verified]"
    spheres:
      - {name: head, centre: [0, 0, 1.630], radius: 0.12}
      - {name: neck, centre: [0, 0, 1.496], radius: 0.08}
      - {name: chest, centre: [0, 0, 1.305], radius: 0.22}
      - {name: pelvis, centre: [0, 0, 1.054], radius: 0.22}
      - {name: upper_arm_l, centre: [0, 0.18, 1.249], radius: 0.19}
      - {name: upper_arm_r, centre: [0, -0.18, 1.249], radius: 0.19}
      - {name: forearm_l, centre: [0, 0.18, 0.829], radius: 0.245}
      - {name: forearm_r, centre: [0, -0.18, 0.829], radius: 0.245}
      - {name: thigh_l, centre: [0, 0.09, 0.713], radius: 0.235}
      - {name: thigh_r, centre: [0, -0.09, 0.713], radius: 0.235}
      - {name: shank_l, centre: [0, 0.09, 0.284], radius: 0.225}
      - {name: shank_r, centre: [0, -0.09, 0.284], radius: 0.225}
      - {name: foot_l, centre: [0.0725, 0.09, 0.035], radius: 0.145}
      - {name: foot_r, centre: [0.0725, -0.09, 0.035], radius: 0.145}
