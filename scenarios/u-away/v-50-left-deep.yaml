# A random swarm of 50 round a U that opens left: robots placed inside it
# hang from parents outside, through the wall. Made after the rule, held out (README).
name: v-50-left-deep
seed: 0
world: {size: [100, 100]}
robots: {count: 50}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[64, 38], [67, 38], [67, 64], [64, 64]]
- polygon: [[25, 38], [64, 38], [64, 41], [25, 41]]
- polygon: [[25, 61], [64, 61], [64, 64], [25, 64]]
