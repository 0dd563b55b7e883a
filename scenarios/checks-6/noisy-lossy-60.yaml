# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# 60 robots, noise 0.05 and 20% of messages lost
name: noisy-lossy-60
seed: 0
world:
  size: [100, 100]
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
sensing: {noise: 0.05}
bus: {drop: 0.2}
