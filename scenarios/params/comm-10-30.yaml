# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 30 robots, comm range 10
name: comm-10-30
seed: 0
world:
  size: [45, 45]
robots: {count: 30, comm_range: 10.0}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
