# One superball-openloop robot where `icosa learn roll` starts its robots: centre 0.7 m up,
# resting on its first equilateral face, flat ground. `icosa sim --policy P --world THIS`
# is the headless twin of config/missions/roll_openloop.yaml.
robots:
  - model: superball-openloop
    position_m: [0.0, 0.0, 0.7]
    face: equilateral
