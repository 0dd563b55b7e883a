# A random swarm of 45 round a U that opens right: robots placed inside it
# hang from parents outside, through the wall. Made after the rule, held out (README).
name: v-45-right-small
seed: 0
world: {size: [100, 100]}
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[40, 40], [43, 40], [43, 64], [40, 64]]
- polygon: [[43, 40], [64, 40], [64, 43], [43, 43]]
- polygon: [[43, 61], [64, 61], [64, 64], [43, 64]]
