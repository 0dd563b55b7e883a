# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# 70 robots in a world 80 wide
name: dense-70-w80
seed: 0
world:
  size: [80, 80]
robots: {count: 70}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
