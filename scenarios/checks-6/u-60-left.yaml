# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 60 random robots round a U 36 wide that opens to the left
name: u-60-left
seed: 0
world:
  size: [100, 100]
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [64, 30]
  - [68, 30]
  - [68, 70]
  - [64, 70]
- polygon:
  - [32, 30]
  - [64, 30]
  - [64, 34]
  - [32, 34]
- polygon:
  - [32, 66]
  - [64, 66]
  - [64, 70]
  - [32, 70]
