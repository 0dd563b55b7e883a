# paper-30 gaining a robot smaller than the elected minimum at round 40, while the swarm
# sorts, set down beside the current minimum: it calls a new election (epoch 1), wins it
# and becomes the root. (Set down anywhere, it may land where the new min-max line has no
# room; a run says so in its warnings, with feasible: false.)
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
  - {round: 40, add: [{id: 30, value: -1.0, beside_rank: 0}]}
