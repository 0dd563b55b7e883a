# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 60 random robots round a disc of radius 20 in the middle
name: big-disc-60
seed: 0
world:
  size: [100, 100]
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- circle:
    center: [50, 50]
    radius: 20
