# A sixth set of checks, made on 13d4548 and run once before any change (see the README).
# a corridor 5 wide and 250 long, 50 robots
name: narrow-50-w5-l250
seed: 0
world:
  size: [250, 5]
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
