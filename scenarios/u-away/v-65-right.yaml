# A random swarm of 65 round a U that opens right: robots placed inside it
# hang from parents outside, through the wall. Made after the rule, held out (README).
name: v-65-right
seed: 0
world: {size: [100, 100]}
robots: {count: 65}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[45, 30], [48, 30], [48, 66], [45, 66]]
- polygon: [[48, 30], [75, 30], [75, 33], [48, 33]]
- polygon: [[48, 63], [75, 63], [75, 66], [48, 66]]
