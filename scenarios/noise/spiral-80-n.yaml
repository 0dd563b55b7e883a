# Sensing noise of 0.04-0.05 on a shape, made on 82d0114 to measure the rule for a noisy
# sensor (README, "A third set of checks"), at the paper's density.
name: spiral-80-n
seed: 0
world: {size: [115.5, 115.5]}
robots: {count: 80}
formation: {shape: spiral}
sensing: {noise: 0.04}
stop: {until: line, max_rounds: 2000}
