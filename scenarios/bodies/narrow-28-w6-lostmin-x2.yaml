# narrow-28-w6-lostmin (scenarios/checks-5 or narrow-2) at twice its size: world, obstacles, places,
# radius, speed, ranges and margin all doubled (see "Bodies of other sizes" in the README).
name: narrow-28-w6-lostmin-x2
seed: 0
world:
  size:
  - 300.0
  - 12.0
robots:
  count: 28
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
events:
- round: 200
  remove_rank:
  - 0
physics:
  substeps: 4
