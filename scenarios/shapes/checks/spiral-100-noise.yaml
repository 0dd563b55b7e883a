# SPEC §10: a shape check made after the rules, at a size or with a fault the rules were
# not tuned on (see the README's "Shapes"), at the paper's density (side 100 * sqrt(n / 60)).
name: spiral-100-noise
seed: 0
world:
  size: [129.1, 129.1]
robots:
  count: 100
formation:
  shape: spiral
stop:
  until: line
  max_rounds: 4000
sensing: {noise: 0.02}
