# paper-30 losing its minimum, the root of the tree. Only the live root advances the
# sequence number, so every robot finds itself cut off, and a new election (epoch 1)
# elects the new minimum. remove_rank 0 is the smallest live key, whatever the seed.
name: faults-remove-min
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
  - {round: 120, remove_rank: [0]}
