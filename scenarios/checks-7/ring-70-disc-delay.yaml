# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# a ring of 70 round a disc, on a bus a round late
name: ring-70-disc-delay
seed: 0
world:
  size: [110, 110]
robots: {count: 70}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
formation: {shape: ring}
bus: {delay: 1}
obstacles:
- circle:
    center: [55.0, 55.0]
    radius: 6.0
