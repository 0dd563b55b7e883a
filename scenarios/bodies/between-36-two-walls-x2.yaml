# between-36-two-walls (scenarios/checks-5 or narrow-2) at twice its size: world, obstacles, places,
# radius, speed, ranges and margin all doubled (see "Bodies of other sizes" in the README).
name: between-36-two-walls-x2
seed: 0
world:
  size:
  - 200.0
  - 200.0
robots:
  list:
  - id: 0
    value: 0.0
    position:
    - 30.0
    - 30.0
  - id: 1
    value: 35.0
    position:
    - 170.0
    - 30.0
  - id: 2
    value: 29.0
    position:
    - 24.0
    - 72.0
  - id: 3
    value: 11.0
    position:
    - 24.0
    - 116.0
  - id: 4
    value: 9.0
    position:
    - 174.0
    - 72.0
  - id: 5
    value: 3.0
    position:
    - 170.0
    - 112.0
  - id: 6
    value: 31.0
    position:
    - 134.66
    - 165.24
  - id: 7
    value: 30.0
    position:
    - 97.0
    - 136.0
  - id: 8
    value: 33.0
    position:
    - 37.02
    - 141.46
  - id: 9
    value: 16.0
    position:
    - 83.1
    - 122.54
  - id: 10
    value: 21.0
    position:
    - 36.34
    - 175.96
  - id: 11
    value: 18.0
    position:
    - 114.8
    - 133.14
  - id: 12
    value: 23.0
    position:
    - 86.54
    - 174.56
  - id: 13
    value: 15.0
    position:
    - 146.7
    - 167.28
  - id: 14
    value: 13.0
    position:
    - 81.02
    - 147.6
  - id: 15
    value: 12.0
    position:
    - 117.96
    - 123.4
  - id: 16
    value: 4.0
    position:
    - 102.22
    - 135.2
  - id: 17
    value: 7.0
    position:
    - 144.36
    - 123.6
  - id: 18
    value: 14.0
    position:
    - 118.3
    - 168.72
  - id: 19
    value: 5.0
    position:
    - 59.56
    - 170.14
  - id: 20
    value: 2.0
    position:
    - 121.98
    - 120.06
  - id: 21
    value: 26.0
    position:
    - 95.44
    - 144.46
  - id: 22
    value: 1.0
    position:
    - 56.42
    - 138.2
  - id: 23
    value: 27.0
    position:
    - 134.8
    - 137.72
  - id: 24
    value: 25.0
    position:
    - 49.38
    - 159.12
  - id: 25
    value: 17.0
    position:
    - 88.32
    - 164.74
  - id: 26
    value: 10.0
    position:
    - 60.62
    - 137.9
  - id: 27
    value: 20.0
    position:
    - 133.98
    - 148.4
  - id: 28
    value: 28.0
    position:
    - 31.88
    - 172.26
  - id: 29
    value: 19.0
    position:
    - 41.16
    - 167.32
  - id: 30
    value: 8.0
    position:
    - 77.82
    - 173.26
  - id: 31
    value: 6.0
    position:
    - 81.92
    - 172.44
  - id: 32
    value: 34.0
    position:
    - 126.38
    - 157.76
  - id: 33
    value: 32.0
    position:
    - 118.94
    - 145.98
  - id: 34
    value: 22.0
    position:
    - 58.84
    - 155.9
  - id: 35
    value: 24.0
    position:
    - 43.92
    - 158.76
  radius: 1.0
  speed: 2.0
  comm_range: 50.0
  sense_range: 10.0
avoidance:
  method: fgm
  margin: 0.2
  orca:
    neighbor_dist: 10.0
stop:
  until: line
  max_rounds: 4000
obstacles:
- polygon:
  - - 50.0
    - 56.0
  - - 190.0
    - 56.0
  - - 190.0
    - 62.0
  - - 50.0
    - 62.0
- polygon:
  - - 10.0
    - 96.0
  - - 150.0
    - 96.0
  - - 150.0
    - 102.0
  - - 10.0
    - 102.0
physics:
  substeps: 4
