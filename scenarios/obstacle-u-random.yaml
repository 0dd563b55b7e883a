# A random swarm of 60 round a U in the middle of the world that opens upward: random
# placement puts robots inside it, and the line runs wherever the min and the max fall
# (robots.fit_line keeps it clear of the U). A path robot inside, with its path
# neighbours out on the line, held there by theirs, can be followed by neither round an
# arm: it leaves the path (controllers/sorting/detour.py). Seed 5 is such a layout.
name: obstacle-u-random
seed: 0
world:
  size: [100, 100]
robots:
  count: 60
avoidance: {method: fgm}
obstacles:
- polygon: [[35, 40], [65, 40], [65, 44], [35, 44]]
- polygon: [[35, 44], [39, 44], [39, 65], [35, 65]]
- polygon: [[61, 44], [65, 44], [65, 65], [61, 65]]
