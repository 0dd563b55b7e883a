# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# 30 robots on a bus that drops 40 % of its messages
name: lossy-30-drop-0.4
seed: 0
world: {size: [90, 90]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.4}
