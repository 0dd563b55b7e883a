# A random swarm of 35 round a U 50 wide that opens down: random placement puts robots
# inside it, where they hang from parents outside, through the wall. Following the wall
# toward the opening, the parent's edge holds such a robot back at full length; it goes
# out as a leaf (controllers/sorting/detour.py). Seed 4 is such a layout.
name: obstacle-u-away
seed: 0
world: {size: [100, 100]}
robots: {count: 35}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 3000}
obstacles:
- polygon: [[25, 61], [75, 61], [75, 65], [25, 65]]
- polygon: [[25, 40], [29, 40], [29, 61], [25, 61]]
- polygon: [[71, 40], [75, 40], [75, 61], [71, 61]]
