# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# five robots
name: small-5
seed: 0
world:
  size: [40, 40]
robots: {count: 5}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
