# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 45 robots, every message three rounds late
name: delay-45-d3
seed: 0
world:
  size: [100, 100]
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {delay: 3}
