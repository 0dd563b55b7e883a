# A random swarm of 50 round a U that opens down: robots placed inside it
# hang from parents outside, through the wall. One of the six the rule was made on (README).
name: u-50-down
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[35, 61], [65, 61], [65, 65], [35, 65]]
- polygon: [[35, 35], [39, 35], [39, 61], [35, 61]]
- polygon: [[61, 35], [65, 35], [65, 61], [61, 61]]
