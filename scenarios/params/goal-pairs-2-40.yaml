# A robot or run parameter the rules were not tuned on, made on 6c0e361 and run before the
# body lengths (see "Other parameters" in the README).
# 40 robots, two goal pairs
name: goal-pairs-2-40
seed: 0
world:
  size: [100, 100]
robots: {count: 40}
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
sorting: {rule: slots, goal_pairs: 2}
