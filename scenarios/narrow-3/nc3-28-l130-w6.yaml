# A corridor 5 to 6.5 wide, made for the branch robots' way round the end and run once with
# and without it (see the README, "Narrow corridors").
name: nc3-28-l130-w6
seed: 0
world: {size: [130, 6]}
robots: {count: 28}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
