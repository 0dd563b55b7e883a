# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 60 robots, comm range 40
name: comm-40-60
seed: 0
world:
  size: [100, 100]
robots: {count: 60, comm_range: 40.0}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
