# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# a corridor 18 wide and 220 long, 60 robots
name: corridor-60-long
seed: 0
world: {size: [220, 18]}
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
