# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 30 robots of speed 0.5
name: slow-30
seed: 0
world:
  size: [100, 100]
robots: {count: 30, speed: 0.5}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
