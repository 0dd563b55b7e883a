# paper-30 losing robot 3 mid-run: its children are orphans; once its silence outlasts the
# neighbour timeout they re-attach to a live neighbour, and sorting goes on.
name: faults-remove-one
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
  - {round: 120, remove: [3]}
