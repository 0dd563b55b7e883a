# A lossy and late bus at once: a quarter of the messages lost, the rest a round late.
name: faults-lossy
seed: 0
world:
  size: [100, 100]
robots:
  count: 30
avoidance:
  method: fgm
bus:
  drop: 0.25
  delay: 1
