# A random swarm of 30 round a U that opens up: robots placed inside it
# hang from parents outside, through the wall. Made after the rule, held out (README).
name: v-30-up
seed: 0
world: {size: [100, 100]}
robots: {count: 30}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[38, 30], [64, 30], [64, 33], [38, 33]]
- polygon: [[38, 33], [41, 33], [41, 58], [38, 58]]
- polygon: [[61, 33], [64, 33], [64, 58], [61, 58]]
