# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 50 robots in a world 55 wide
name: dense-50
seed: 0
world:
  size: [55, 55]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
