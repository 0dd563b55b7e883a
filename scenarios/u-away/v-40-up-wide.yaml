# A random swarm of 40 round a U that opens up: robots placed inside it
# hang from parents outside, through the wall. Made after the rule, held out (README).
name: v-40-up-wide
seed: 0
world: {size: [100, 100]}
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[22, 45], [70, 45], [70, 48], [22, 48]]
- polygon: [[22, 48], [25, 48], [25, 67], [22, 67]]
- polygon: [[67, 48], [70, 48], [70, 67], [67, 67]]
