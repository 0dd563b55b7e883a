# A corridor 5 to 6.5 wide, made for the branch robots' way round the end and run once with
# and without it (see the README, "Narrow corridors").
name: nc3-26-l100-w5
seed: 0
world: {size: [100, 5]}
robots: {count: 26}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
