# Between spiral-60 and spiral-1000: 250 robots sort themselves into a spiral, at the
# paper's density (side 100 * sqrt(n / 60)).
name: spiral-250
seed: 0
world:
  size: [204.1, 204.1]
robots:
  count: 250
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 5000
