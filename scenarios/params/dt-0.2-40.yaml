# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 40 robots, rounds of 0.2 s
name: dt-0.2-40
seed: 0
world:
  size: [100, 100]
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
physics: {round_dt: 0.2}
