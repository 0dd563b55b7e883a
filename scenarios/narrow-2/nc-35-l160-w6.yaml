# A corridor 5 to 7 wide, made after the narrow-corridor rules and run once on f91bd9c (see the
# README, "Narrow corridors").
name: nc-35-l160-w6
seed: 0
world: {size: [160, 6]}
robots: {count: 35}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
