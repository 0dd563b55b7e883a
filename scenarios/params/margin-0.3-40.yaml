# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 40 robots, avoidance margin 0.3
name: margin-0.3-40
seed: 0
world:
  size: [100, 100]
robots: {count: 40}
avoidance: {method: fgm, margin: 0.3}
stop: {until: line, max_rounds: 4000}
