# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# a spiral of 40 robots of radius 0.3
name: spiral-40-r0.3
seed: 0
world:
  size: [60, 60]
robots: {count: 40, radius: 0.3}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
formation: {shape: spiral, spacing: 0.8}
physics: {substeps: 8}
