# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 40 robots in a world 130 wide
name: sparse-40
seed: 0
world:
  size: [130, 130]
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
