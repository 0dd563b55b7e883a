# A corridor 5 to 7 wide, made after the narrow-corridor rules and run once on f91bd9c (see the
# README, "Narrow corridors").
name: nc-15-l80-w5.5
seed: 0
world: {size: [80, 5.5]}
robots: {count: 15}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
