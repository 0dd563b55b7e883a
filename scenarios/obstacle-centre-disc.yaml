# A random swarm around a disc in the middle of the world (radius 12): for many layouts
# the path first wraps round the disc, like a string on a peg, and must come off it.
# Random placement keeps the min-max segment itself clear of the disc (robots.fit_line).
name: obstacle-centre-disc
seed: 0
world:
  size: [100, 100]
robots:
  count: 40
avoidance: {method: fgm}
obstacles:
- circle: {center: [50, 45], radius: 12}
