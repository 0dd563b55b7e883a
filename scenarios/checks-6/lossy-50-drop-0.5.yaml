# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 50 robots, half of all messages lost
name: lossy-50-drop-0.5
seed: 0
world:
  size: [100, 100]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.5}
