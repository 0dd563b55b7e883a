# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 40 robots, sensing range 3
name: sense-3-40
seed: 0
world:
  size: [100, 100]
robots: {count: 40, sense_range: 3.0}
avoidance:
  method: fgm
  orca: {neighbor_dist: 3.0}
stop: {until: line, max_rounds: 4000}
