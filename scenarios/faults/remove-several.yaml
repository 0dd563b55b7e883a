# paper-30 losing three robots at once (check the run's warnings: a removal that splits
# the communication graph is reported, since then no algorithm can rejoin the groups).
name: faults-remove-several
seed: 1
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
events:
  - {round: 120, remove: [3, 7, 11]}
