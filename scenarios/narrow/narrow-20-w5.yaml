# Corridors narrower than a line and two lanes (see the README, "Narrow corridors").
name: narrow-20-w5
seed: 0
world: {size: [100, 5]}
robots: {count: 20}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
