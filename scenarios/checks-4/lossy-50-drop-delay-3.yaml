# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# 50 robots, a bus that drops 15 % and delays 3 rounds
name: lossy-50-drop-delay-3
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.15, delay: 3}
