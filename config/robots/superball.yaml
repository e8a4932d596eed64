# SUPERball as simulated for flop-and-roll (dissertation chapter 5).
# Where every number comes from ("5.3" = section 5.3 of
# shared/seed/000_bb9e59fd8f671da3.txt):
#   nodes: the symmetric icosahedron of shared/FACTS.md for strut length L = 1.5 m
#     (a = L/2 = 0.75, b = L/4 = 0.375); every muscle is then L*sqrt(6)/4 =
#     0.9186 m long and every rod 1.5 m.
#   rods: 1.5 m struts of 3 kg each (5.3: "each strut is 1.5m in length, 3 kg
#     in weight"); radius 0.0175 m (7.4: SUPERball's tubes are 35 mm in
#     diameter; also the end-cap contact radius). tube_mass_fraction 0.15
#     (7.4: the tubes, aluminium with a 1.25 mm wall, "currently account for
#     15% of the robot's mass"; the rest sits in the end caps, each housing
#     a motor and a battery), so each end cap is (1 - 0.15) * 3 / 2 = 1.275 kg.
#   muscles: all 24 active (5.3: "24 active muscles controlled by 24
#     controllers"); stiffness 3000 N/m (5.3: "elasticity coefficient ... is
#     3 kN/m"). damping 8.7 N s/m: chosen, 10 % of critical. The 7.1 model has
#     none (|F| = (l - r) c), but the real cables and their springs dissipate
#     some energy, and without any a settled robot rings for many seconds.
#     Critical damping of one cable between two end caps of m_c = 1.275 kg
#     (reduced mass m_c / 2 = 0.6375 kg): 2 sqrt(3000 * 0.6375) = 87.5 N s/m;
#     10 % of it, 8.7 N s/m, removes the ringing (a 0.09 s period) within a few
#     periods without slowing the flops much.
#   rest_length_m 0.90: chosen so the prestressed symmetric shape holds each
#     muscle at 3000 * (0.9186 - 0.90) = 56 N, about a third (37%) of the
#     150 N tension limit, and close to the 50 N average tension of SUPERball's
#     real configuration (7.4).
#   motor: speed 0.3 m/s (5.3: "the muscles have a rate of change in length of
#     0.3 m/s"; 5.3.4 mentions 0.2 m/s as "the default configuration" - we
#     follow 5.3's stated experiment setup). tension_limit 150 N (7.1: NTRT's
#     motors "cannot handle tensions that are higher than a given threshold
#     (150 N)"; chapter 5 ran in NTRT; the hardware itself is built for 500 N,
#     7.4). max_rest_length 1.1 m (4.1: the cable's "maximum length of 1.1
#     meters"). min_rest_length 0.5 m: chosen, Figure 4.1 pulls a muscle
#     of this robot to 0.5 m, and 5.3.3 reports lengths down to 0.65 m.
#   contact: chosen, the text gives none (NTRT used Bullet's contact):
#     stiffness 1e5 N/m with 1 s/m Hunt-Crossley dissipation (a stiff floor
#     that still steps stably at 1 ms); friction 1.0 static / 0.8 dynamic (a
#     grippy floor so rolling does not slip; 7.3 notes the real robot fails to
#     roll on slippery ground). Static friction holds: each contact is tied
#     to an anchor by a tangential spring of 1e5 N/m (as stiff as the floor:
#     0.2 mm of give under 20 N) and a 300 N s/m damper (about half of
#     critical for an end cap's effective mass, ~1 kg); it slides at mu_d Fn
#     once that force passes mu_s Fn (docs/sim.md, "Friction").
#
# Numbering (ours, zero-based): nodes 0-11, rods 0-5 (rod r joins nodes 2r and
# 2r+1), muscles m0-m23 in the order of the project's shared/FACTS.md and of
# sim/geometry/icosahedron.cpp. The dissertation numbers nodes 1-12 and
# muscles 1-24 in Figures 2.1-2.2 (a connectivity matrix that is an image, not
# in its text); its text lists only the 8 equilateral triangles (2.1):
# (1,3,5) (1,4,7) (2,3,6) (2,4,8) (5,9,11) (7,10,11) (6,9,12) (8,10,12), and
# no rod or muscle list. So no mapping to its numbers (e.g. "muscle 13" of
# Figure 4.1) is claimed: ours are simply FACTS.md's order. Our equilateral
# faces are (0,6,11) (0,7,9) (1,4,11) (1,5,9) (2,6,10) (2,7,8) (3,4,10) (3,5,8);
# the other 12 hull faces are isosceles (two muscles and the 0.75 m gap between
# the ends of two parallel rods).

name: superball
topology: icosahedron

nodes:
  - [-0.75, 0.0, 0.375]    # 0   rods along x
  - [0.75, 0.0, 0.375]     # 1
  - [-0.75, 0.0, -0.375]   # 2
  - [0.75, 0.0, -0.375]    # 3
  - [0.375, -0.75, 0.0]    # 4   rods along y
  - [0.375, 0.75, 0.0]     # 5
  - [-0.375, -0.75, 0.0]   # 6
  - [-0.375, 0.75, 0.0]    # 7
  - [0.0, 0.375, -0.75]    # 8   rods along z
  - [0.0, 0.375, 0.75]     # 9
  - [0.0, -0.375, -0.75]   # 10
  - [0.0, -0.375, 0.75]    # 11

rod_defaults: {mass_kg: 3.0, radius_m: 0.0175, tube_mass_fraction: 0.15}
rods:
  - {name: rod0, nodes: [0, 1]}
  - {name: rod1, nodes: [2, 3]}
  - {name: rod2, nodes: [4, 5]}
  - {name: rod3, nodes: [6, 7]}
  - {name: rod4, nodes: [8, 9]}
  - {name: rod5, nodes: [10, 11]}

muscle_defaults: {stiffness_n_m: 3000.0, damping_n_s_m: 8.7, rest_length_m: 0.9}
muscles:
  - {name: m0, nodes: [0, 6]}
  - {name: m1, nodes: [0, 7]}
  - {name: m2, nodes: [0, 9]}
  - {name: m3, nodes: [0, 11]}
  - {name: m4, nodes: [1, 4]}
  - {name: m5, nodes: [1, 5]}
  - {name: m6, nodes: [1, 9]}
  - {name: m7, nodes: [1, 11]}
  - {name: m8, nodes: [2, 6]}
  - {name: m9, nodes: [2, 7]}
  - {name: m10, nodes: [2, 8]}
  - {name: m11, nodes: [2, 10]}
  - {name: m12, nodes: [3, 4]}
  - {name: m13, nodes: [3, 5]}
  - {name: m14, nodes: [3, 8]}
  - {name: m15, nodes: [3, 10]}
  - {name: m16, nodes: [4, 10]}
  - {name: m17, nodes: [4, 11]}
  - {name: m18, nodes: [5, 8]}
  - {name: m19, nodes: [5, 9]}
  - {name: m20, nodes: [6, 10]}
  - {name: m21, nodes: [6, 11]}
  - {name: m22, nodes: [7, 8]}
  - {name: m23, nodes: [7, 9]}

motor: {speed_m_s: 0.3, tension_limit_n: 150.0, min_rest_length_m: 0.5, max_rest_length_m: 1.1}

contact:
  stiffness_n_m: 1.0e5
  dissipation_s_m: 1.0
  static_friction: 1.0
  dynamic_friction: 0.8
  friction_stiffness_n_m: 1.0e5
  friction_damping_n_s_m: 600.0
