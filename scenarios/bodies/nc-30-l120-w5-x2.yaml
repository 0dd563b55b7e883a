# nc-30-l120-w5 (scenarios/checks-5 or narrow-2) at twice its size: world, obstacles, places,
# radius, speed, ranges and margin all doubled (see "Bodies of other sizes" in the README).
name: nc-30-l120-w5-x2
seed: 0
world:
  size:
  - 240.0
  - 10.0
robots:
  count: 30
  radius: 1.0
  speed: 2.0
  comm_range: 50.0
  sense_range: 10.0
avoidance:
  method: fgm
  margin: 0.2
  orca:
    neighbor_dist: 10.0
stop:
  until: line
  max_rounds: 4000
physics:
  substeps: 4
