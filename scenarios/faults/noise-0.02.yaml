# paper-30 with an unreliable sensing (noise: 0.02): the handshake must neither double-attach nor
# lose a robot, and the tree must never break.
name: faults-noise-0.02
seed: 0
world:
  size: [100, 100]
robots:
  count: 30
  radius: 0.5
  speed: 1.0
  comm_range: 25.0
  sense_range: 5.0
avoidance:
  method: fgm
sensing:
 noise: 0.02
