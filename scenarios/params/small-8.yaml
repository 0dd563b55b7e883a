# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# eight robots
name: small-8
seed: 0
world:
  size: [50, 50]
robots: {count: 8}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
