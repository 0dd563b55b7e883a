# A corridor 5 to 7 wide, made after the narrow-corridor rules and run once on f91bd9c (see the
# README, "Narrow corridors").
name: nc-20-l90-w6
seed: 0
world: {size: [90, 6]}
robots: {count: 20}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
