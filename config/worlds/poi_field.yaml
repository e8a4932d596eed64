# The field of config/missions/poi_mission.yaml: 30 m x 30 m ([0, 30] in x and y), six
# superball-openloop robots (the model of the shipped flop-and-roll policy) on a circle of
# 4.5 m around (15, 15.5), 4.5 m apart (robots that meet can tangle), each on an
# equilateral face, and six obstacles between them and the POIs (the
# mission file lists the POIs). The router reads the same obstacles from this file.
step_s: 0.001
threads: 2             # the robots split over two Simbody systems (robot contact still found)
obstacles:
  - box: {centre_m: [15, 8], size_m: [10, 1, 1]}             # a wall south of the start
  - box: {centre_m: [8, 21], size_m: [4, 4, 1], yaw_deg: 30}
  - box: {centre_m: [23, 21], size_m: [1, 7, 1], yaw_deg: -20}
  - cylinder: {centre_m: [21, 10], radius_m: 1.5, height_m: 1}
  - cylinder: {centre_m: [8, 11], radius_m: 1.2, height_m: 1}
  - cylinder: {centre_m: [15, 22], radius_m: 1.0, height_m: 1}
robots:
  - {model: superball-openloop, position_m: [15.00, 20.00, 0.7], face: equilateral}
  - {model: superball-openloop, position_m: [11.10, 17.75, 0.7], face: equilateral}
  - {model: superball-openloop, position_m: [11.10, 13.25, 0.7], face: equilateral}
  - {model: superball-openloop, position_m: [15.00, 11.00, 0.7], face: equilateral}
  - {model: superball-openloop, position_m: [18.90, 13.25, 0.7], face: equilateral}
  - {model: superball-openloop, position_m: [18.90, 17.75, 0.7], face: equilateral}
