# A random swarm of 55 round a U that opens left: robots placed inside it
# hang from parents outside, through the wall. One of the six the rule was made on (README).
name: u-55-left
seed: 0
world: {size: [100, 100]}
robots: {count: 55}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[61, 35], [65, 35], [65, 65], [61, 65]]
- polygon: [[35, 35], [61, 35], [61, 39], [35, 39]]
- polygon: [[35, 61], [61, 61], [61, 65], [35, 65]]
