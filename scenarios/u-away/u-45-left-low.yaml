# A random swarm of 45 round a U that opens left: robots placed inside it
# hang from parents outside, through the wall. One of the six the rule was made on (README).
name: u-45-left-low
seed: 0
world: {size: [100, 100]}
robots: {count: 45}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[66, 15], [70, 15], [70, 45], [66, 45]]
- polygon: [[40, 15], [66, 15], [66, 19], [40, 19]]
- polygon: [[40, 41], [66, 41], [66, 45], [40, 45]]
