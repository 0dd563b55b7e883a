# A corridor 5 to 6.5 wide, made for the branch robots' way round the end and run once with
# and without it (see the README, "Narrow corridors").
name: nc3-38-l150-w6.5
seed: 0
world: {size: [150, 6.5]}
robots: {count: 38}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
