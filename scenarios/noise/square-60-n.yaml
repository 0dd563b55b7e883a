# Sensing noise of 0.04-0.05 on a shape, made on 82d0114 to measure the rule for a noisy
# sensor (README, "A third set of checks"), at the paper's density.
name: square-60-n
seed: 0
world: {size: [100, 100]}
robots: {count: 60}
formation: {shape: square}
sensing: {noise: 0.05}
stop: {until: line, max_rounds: 2000}
