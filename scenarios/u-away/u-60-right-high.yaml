# A random swarm of 60 round a U that opens right: robots placed inside it
# hang from parents outside, through the wall. One of the six the rule was made on (README).
name: u-60-right-high
seed: 0
world: {size: [100, 100]}
robots: {count: 60}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[30, 55], [34, 55], [34, 85], [30, 85]]
- polygon: [[34, 55], [60, 55], [60, 59], [34, 59]]
- polygon: [[34, 81], [60, 81], [60, 85], [34, 85]]
