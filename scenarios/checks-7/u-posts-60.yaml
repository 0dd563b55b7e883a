# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# a U and four posts
name: u-posts-60
seed: 0
world:
  size: [100, 100]
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [30, 55]
  - [70, 55]
  - [70, 58]
  - [30, 58]
- polygon:
  - [30, 58]
  - [33, 58]
  - [33, 80]
  - [30, 80]
- polygon:
  - [67, 58]
  - [70, 58]
  - [70, 80]
  - [67, 80]
- circle:
    center: [20.0, 30.0]
    radius: 2.0
- circle:
    center: [40.0, 30.0]
    radius: 2.0
- circle:
    center: [60.0, 30.0]
    radius: 2.0
- circle:
    center: [80.0, 30.0]
    radius: 2.0
