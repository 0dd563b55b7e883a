# A random swarm of 40 round a U that opens right: robots placed inside it
# hang from parents outside, through the wall. One of the six the rule was made on (README).
name: u-40-right
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[35, 35], [39, 35], [39, 65], [35, 65]]
- polygon: [[39, 35], [65, 35], [65, 39], [39, 39]]
- polygon: [[39, 61], [65, 61], [65, 65], [39, 65]]
