# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# a corridor 7 wide, 20 % loss and two rounds late
name: narrow-28-w7-lossy-delay
seed: 0
world:
  size: [140, 7]
robots: {count: 28}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
bus: {drop: 0.2, delay: 2}
