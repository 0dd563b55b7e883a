# Between spiral-60 and spiral-1000: 500 robots sort themselves into a spiral, at the
# paper's density (side 100 * sqrt(n / 60)).
name: spiral-500
seed: 0
world:
  size: [288.7, 288.7]
robots:
  count: 500
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 5000
