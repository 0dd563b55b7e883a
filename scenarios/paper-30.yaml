# The paper's set-up (section 5): 30 robots in a 100 x 100 world.
name: paper-30
seed: 0
world:
  size: [100, 100]
robots:
  count: 30
  radius: 0.5
  speed: 1.0
  comm_range: 25.0
  sense_range: 5.0
avoidance:
  method: fgm
