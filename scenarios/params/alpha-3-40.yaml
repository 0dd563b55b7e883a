# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 40 robots, alpha 3 beta 0.5
name: alpha-3-40
seed: 0
world:
  size: [100, 100]
robots: {count: 40}
avoidance: {method: fgm, alpha: 3.0, beta: 0.5}
stop: {until: line, max_rounds: 4000}
