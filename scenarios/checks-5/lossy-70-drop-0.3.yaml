# A fifth set of checks, made on d73e8d9 and run once before any change (see the README).
# 70 robots, 30% of messages lost
name: lossy-70-drop-0.3
seed: 0
world:
  size: [110, 110]
robots: {count: 70}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.3}
