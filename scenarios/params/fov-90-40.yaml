# A robot or run parameter the rules were not tuned on, made on 1a1edc3 and run once on it
# (see "Other parameters" in the README).
# 40 robots, follow-the-gap's field of view 90 degrees
name: fov-90-40
seed: 0
world:
  size: [100, 100]
robots: {count: 40}
avoidance: {method: fgm, fov_deg: 90}
stop: {until: line, max_rounds: 4000}
