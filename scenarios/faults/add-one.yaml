# paper-30 gaining a robot at round 40, while the swarm sorts: it hears only robots
# that already go, attaches to the nearest one and is sorted in.
name: faults-add-one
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
  - {round: 40, add: [{id: 30, value: 14.5, position: [50, 50]}]}
