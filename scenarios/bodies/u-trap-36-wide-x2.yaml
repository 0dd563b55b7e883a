# u-trap-36-wide (scenarios/checks-5 or narrow-2) at twice its size: world, obstacles, places,
# radius, speed, ranges and margin all doubled (see "Bodies of other sizes" in the README).
name: u-trap-36-wide-x2
seed: 0
world:
  size:
  - 220.0
  - 200.0
robots:
  list:
  - id: 0
    value: 0.0
    position:
    - 44.0
    - 48.0
  - id: 1
    value: 35.0
    position:
    - 176.0
    - 48.0
  - id: 2
    value: 5.0
    position:
    - 48.0
    - 88.0
  - id: 3
    value: 22.0
    position:
    - 172.0
    - 88.0
  - id: 4
    value: 21.0
    position:
    - 76.86
    - 102.78
  - id: 5
    value: 30.0
    position:
    - 134.1
    - 121.44
  - id: 6
    value: 28.0
    position:
    - 77.54
    - 113.38
  - id: 7
    value: 23.0
    position:
    - 108.32
    - 98.62
  - id: 8
    value: 12.0
    position:
    - 128.76
    - 96.14
  - id: 9
    value: 8.0
    position:
    - 101.3
    - 117.9
  - id: 10
    value: 16.0
    position:
    - 104.46
    - 121.68
  - id: 11
    value: 3.0
    position:
    - 129.02
    - 141.64
  - id: 12
    value: 17.0
    position:
    - 92.74
    - 125.02
  - id: 13
    value: 1.0
    position:
    - 125.7
    - 105.8
  - id: 14
    value: 4.0
    position:
    - 93.88
    - 106.96
  - id: 15
    value: 11.0
    position:
    - 141.34
    - 121.6
  - id: 16
    value: 7.0
    position:
    - 107.7
    - 131.76
  - id: 17
    value: 6.0
    position:
    - 99.94
    - 94.9
  - id: 18
    value: 27.0
    position:
    - 122.84
    - 140.3
  - id: 19
    value: 14.0
    position:
    - 86.58
    - 124.02
  - id: 20
    value: 25.0
    position:
    - 93.86
    - 130.06
  - id: 21
    value: 9.0
    position:
    - 127.78
    - 101.82
  - id: 22
    value: 31.0
    position:
    - 136.4
    - 125.52
  - id: 23
    value: 34.0
    position:
    - 124.62
    - 134.28
  - id: 24
    value: 26.0
    position:
    - 104.28
    - 130.98
  - id: 25
    value: 2.0
    position:
    - 140.28
    - 95.52
  - id: 26
    value: 29.0
    position:
    - 137.98
    - 111.28
  - id: 27
    value: 13.0
    position:
    - 139.7
    - 104.88
  - id: 28
    value: 19.0
    position:
    - 114.94
    - 111.58
  - id: 29
    value: 24.0
    position:
    - 119.04
    - 100.62
  - id: 30
    value: 10.0
    position:
    - 84.42
    - 130.34
  - id: 31
    value: 18.0
    position:
    - 130.18
    - 120.62
  - id: 32
    value: 15.0
    position:
    - 143.68
    - 101.12
  - id: 33
    value: 33.0
    position:
    - 138.08
    - 99.12
  - id: 34
    value: 32.0
    position:
    - 118.56
    - 142.42
  - id: 35
    value: 20.0
    position:
    - 132.96
    - 132.66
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
  - - 64.0
    - 76.0
  - - 156.0
    - 76.0
  - - 156.0
    - 84.0
  - - 64.0
    - 84.0
- polygon:
  - - 64.0
    - 84.0
  - - 72.0
    - 84.0
  - - 72.0
    - 152.0
  - - 64.0
    - 152.0
- polygon:
  - - 148.0
    - 84.0
  - - 156.0
    - 84.0
  - - 156.0
    - 152.0
  - - 148.0
    - 152.0
physics:
  substeps: 4
