# A random swarm of 55 round a U that opens down: robots placed inside it
# hang from parents outside, through the wall. Made after the rule, held out (README).
name: v-55-down-offset
seed: 0
world: {size: [100, 100]}
robots: {count: 55}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[20, 54], [52, 54], [52, 57], [20, 57]]
- polygon: [[20, 25], [23, 25], [23, 54], [20, 54]]
- polygon: [[49, 25], [52, 25], [52, 54], [49, 54]]
