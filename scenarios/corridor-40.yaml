# A narrow corridor: 40 robots at random in a 150 x 22 world. The line between the
# elected min and max has to fit the corridor, and robots pass each other in little room.
name: corridor-40
seed: 0
world:
  size: [150, 22]
robots:
  count: 40
avoidance: {method: fgm}
