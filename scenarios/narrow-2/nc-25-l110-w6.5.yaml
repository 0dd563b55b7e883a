# A corridor 5 to 7 wide, made after the narrow-corridor rules and run once on f91bd9c (see the
# README, "Narrow corridors").
name: nc-25-l110-w6.5
seed: 0
world: {size: [110, 6.5]}
robots: {count: 25}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
