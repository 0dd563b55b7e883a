# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 40 robots, comm range 15
name: comm-15-40
seed: 0
world:
  size: [70, 70]
robots: {count: 40, comm_range: 15.0}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
