# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 50 robots among nine posts of radius 3
name: forest-50
seed: 0
world:
  size: [100, 100]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- circle:
    center: [25, 25]
    radius: 3
- circle:
    center: [25, 50]
    radius: 3
- circle:
    center: [25, 75]
    radius: 3
- circle:
    center: [50, 25]
    radius: 3
- circle:
    center: [50, 50]
    radius: 3
- circle:
    center: [50, 75]
    radius: 3
- circle:
    center: [75, 25]
    radius: 3
- circle:
    center: [75, 50]
    radius: 3
- circle:
    center: [75, 75]
    radius: 3
