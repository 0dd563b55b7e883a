# A fourth set of checks, made on 3f4a6a7 and run once before any change (see the README).
# a corridor 20 wide with three posts in it, 36 robots
name: corridor-36-posts
seed: 0
world: {size: [160, 20]}
robots: {count: 36}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
obstacles:
- {circle: {center: [40, 6], radius: 2}}
- {circle: {center: [80, 14], radius: 2}}
- {circle: {center: [120, 6], radius: 2}}
