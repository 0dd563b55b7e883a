# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 50 random robots round two U's that face each other
name: two-u-50
seed: 0
world:
  size: [110, 100]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- polygon:
  - [15, 35]
  - [19, 35]
  - [19, 65]
  - [15, 65]
- polygon:
  - [19, 35]
  - [45, 35]
  - [45, 39]
  - [19, 39]
- polygon:
  - [19, 61]
  - [45, 61]
  - [45, 65]
  - [19, 65]
- polygon:
  - [91, 35]
  - [95, 35]
  - [95, 65]
  - [91, 65]
- polygon:
  - [65, 35]
  - [91, 35]
  - [91, 39]
  - [65, 39]
- polygon:
  - [65, 61]
  - [91, 61]
  - [91, 65]
  - [65, 65]
