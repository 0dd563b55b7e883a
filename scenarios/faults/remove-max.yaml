# paper-30 losing its maximum, the end of the main path: the subtree maxima are
# recomputed from live children only, so the stale key expires and the path ends at
# the new maximum. remove_rank -1 is the largest live key, whatever the seed.
name: faults-remove-max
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
  - {round: 120, remove_rank: [-1]}
