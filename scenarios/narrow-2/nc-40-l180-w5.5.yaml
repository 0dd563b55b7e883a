# A corridor 5 to 7 wide, made after the narrow-corridor rules and run once on f91bd9c (see the
# README, "Narrow corridors").
name: nc-40-l180-w5.5
seed: 0
world: {size: [180, 5.5]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
