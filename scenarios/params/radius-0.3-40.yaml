# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 40 robots of radius 0.3
name: radius-0.3-40
seed: 0
world:
  size: [80, 80]
robots: {count: 40, radius: 0.3}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
physics: {substeps: 8}
