# A random swarm of 35 round a U that opens down: robots placed inside it
# hang from parents outside, through the wall. One of the six the rule was made on (README).
name: u-35-down-wide
seed: 0
world: {size: [100, 100]}
robots: {count: 35}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[25, 61], [75, 61], [75, 65], [25, 65]]
- polygon: [[25, 40], [29, 40], [29, 61], [25, 61]]
- polygon: [[71, 40], [75, 40], [75, 61], [71, 61]]
