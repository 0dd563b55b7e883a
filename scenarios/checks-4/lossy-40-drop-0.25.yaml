# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# 40 robots on a bus that drops a quarter of its messages
name: lossy-40-drop-0.25
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.25}
