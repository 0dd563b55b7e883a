# Corridors narrower than a line and two lanes (see the README, "Narrow corridors").
name: narrow-30-w7-lostmin
seed: 0
world: {size: [130, 7]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
events:
- {round: 60, remove_rank: [0]}
