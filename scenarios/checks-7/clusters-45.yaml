# A seventh set of checks, made on ba69f06 and run once before any change (see the README).
# two clusters of 20 in opposite corners, joined by a chain of five
name: clusters-45
seed: 0
world:
  size: [100, 100]
robots:
  list:
  - id: 0
    value: 3.0
    position: [10.03, 11.84]
  - id: 1
    value: 26.0
    position: [18.62, 15.99]
  - id: 2
    value: 30.0
    position: [10.13, 14.2]
  - id: 3
    value: 18.0
    position: [14.75, 10.92]
  - id: 4
    value: 16.0
    position: [17.81, 10.36]
  - id: 5
    value: 17.0
    position: [13.69, 15.2]
  - id: 6
    value: 44.0
    position: [17.85, 20.48]
  - id: 7
    value: 11.0
    position: [12.41, 16.78]
  - id: 8
    value: 36.0
    position: [17.35, 12.51]
  - id: 9
    value: 10.0
    position: [9.02, 20.68]
  - id: 10
    value: 9.0
    position: [12.58, 12.77]
  - id: 11
    value: 40.0
    position: [14.66, 18.28]
  - id: 12
    value: 4.0
    position: [9.36, 17.48]
  - id: 13
    value: 5.0
    position: [17.19, 18.84]
  - id: 14
    value: 8.0
    position: [19.54, 10.23]
  - id: 15
    value: 14.0
    position: [19.2, 13.73]
  - id: 16
    value: 20.0
    position: [15.74, 13.8]
  - id: 17
    value: 31.0
    position: [11.16, 17.96]
  - id: 18
    value: 32.0
    position: [20.57, 16.48]
  - id: 19
    value: 1.0
    position: [16.08, 17.03]
  - id: 20
    value: 29.0
    position: [87.03, 85.28]
  - id: 21
    value: 23.0
    position: [85.66, 81.38]
  - id: 22
    value: 22.0
    position: [84.77, 85.43]
  - id: 23
    value: 2.0
    position: [88.29, 83.72]
  - id: 24
    value: 13.0
    position: [79.24, 85.33]
  - id: 25
    value: 25.0
    position: [81.46, 87.9]
  - id: 26
    value: 41.0
    position: [83.66, 83.57]
  - id: 27
    value: 35.0
    position: [89.91, 83.72]
  - id: 28
    value: 27.0
    position: [85.56, 90.06]
  - id: 29
    value: 37.0
    position: [85.76, 87.93]
  - id: 30
    value: 34.0
    position: [90.37, 89.11]
  - id: 31
    value: 43.0
    position: [87.93, 88.76]
  - id: 32
    value: 12.0
    position: [88.84, 82.05]
  - id: 33
    value: 38.0
    position: [82.14, 85.86]
  - id: 34
    value: 33.0
    position: [87.48, 80.06]
  - id: 35
    value: 39.0
    position: [83.86, 86.98]
  - id: 36
    value: 42.0
    position: [82.99, 81.37]
  - id: 37
    value: 6.0
    position: [80.76, 82.36]
  - id: 38
    value: 7.0
    position: [80.51, 83.98]
  - id: 39
    value: 24.0
    position: [91.0, 80.72]
  - id: 40
    value: 19.0
    position: [29.0, 32.0]
  - id: 41
    value: 15.0
    position: [39.5, 42.5]
  - id: 42
    value: 28.0
    position: [50.0, 53.0]
  - id: 43
    value: 21.0
    position: [60.5, 63.5]
  - id: 44
    value: 0.0
    position: [71.0, 74.0]
avoidance: {method: fgm}
stop: {until: line, max_rounds: 4000}
