# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# a corridor 12 wide and 120 long, 30 robots
name: corridor-30-width-12
seed: 0
world: {size: [120, 12]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
