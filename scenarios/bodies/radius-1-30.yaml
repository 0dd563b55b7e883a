# Robots of radius 1 (see "Bodies of other sizes" in the README).
name: radius-1-30
seed: 0
world:
  size: [100, 100]
robots: {count: 30, radius: 1.0, sense_range: 8.0}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
