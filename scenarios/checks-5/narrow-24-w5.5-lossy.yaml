# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# a corridor 5.5 wide, 24 robots, 10% of messages lost
name: narrow-24-w5.5-lossy
seed: 0
world:
  size: [120, 5.5]
robots: {count: 24}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.1}
