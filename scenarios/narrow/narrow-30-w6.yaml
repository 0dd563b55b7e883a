# Corridors narrower than a line and two lanes (see the README, "Narrow corridors").
name: narrow-30-w6
seed: 0
world: {size: [140, 6]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
