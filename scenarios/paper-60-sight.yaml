# paper-60 with the experimental line-of-sight rule (sorting.line_of_sight, README):
# a robot takes a new parent only if no path robot it senses lies across the way.
name: paper-60-sight
seed: 0
world:
  size: [100, 100]
robots:
  count: 60
  radius: 0.5
  speed: 1.0
  comm_range: 25.0
  sense_range: 5.0
avoidance:
  method: fgm
sorting:
  line_of_sight: true
