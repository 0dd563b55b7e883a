# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# a corridor 9 wide, 20 robots
name: corridor-20-width-9
seed: 0
world: {size: [90, 9]}
robots: {count: 20}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
