# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# a ring of 40 robots of radius 1
name: ring-40-r1
seed: 0
world:
  size: [100, 100]
robots: {count: 40, radius: 1.0, sense_range: 8.0}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
formation: {shape: ring, spacing: 2.4}
