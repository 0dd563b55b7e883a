# Robots of radius 1 (see "Bodies of other sizes" in the README).
name: radius-1-corridor-20
seed: 0
world:
  size: [120, 10]
robots: {count: 20, radius: 1.0, sense_range: 8.0}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
