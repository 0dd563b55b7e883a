# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 60 robots in a world 300 x 30
name: wide-60
seed: 0
world:
  size: [300, 30]
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
