# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# eight posts on a ring round the centre
name: ring-of-posts-50
seed: 0
world:
  size: [100, 100]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- circle:
    center: [75.0, 50.0]
    radius: 3.0
- circle:
    center: [67.67766952966369, 67.67766952966369]
    radius: 3.0
- circle:
    center: [50.0, 75.0]
    radius: 3.0
- circle:
    center: [32.32233047033631, 67.67766952966369]
    radius: 3.0
- circle:
    center: [25.0, 50.0]
    radius: 3.0
- circle:
    center: [32.32233047033631, 32.32233047033631]
    radius: 3.0
- circle:
    center: [49.99999999999999, 25.0]
    radius: 3.0
- circle:
    center: [67.67766952966369, 32.32233047033631]
    radius: 3.0
