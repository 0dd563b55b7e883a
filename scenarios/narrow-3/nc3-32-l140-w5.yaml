# A corridor 5 to 6.5 wide, made for the branch robots' way round the end and run once with
# and without it (see the README, "Narrow corridors").
name: nc3-32-l140-w5
seed: 0
world: {size: [140, 5]}
robots: {count: 32}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
