# paper-30 gaining a robot smaller than the elected minimum: it calls a new election
# (epoch 1), wins it and becomes the root. Seed 6: with follow-the-gap, seeds 0, 1, 4
# and 5 jam after sorting (docs/RESULTS.md); point robots converge on every seed.
name: faults-add-min
seed: 6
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
  - {round: 120, add: [{id: 30, value: -1.0, position: [50, 50]}]}
