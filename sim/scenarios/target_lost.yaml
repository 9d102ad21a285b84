name: target_lost
description: An enemy crosses far ahead and leaves the view; kestrel must hand the vehicle back to the mission within t_R + 1 s of the last detection.
duration_s: 40
seed: 81
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 3
  mission: [[200, 0, -20]]
enemies:
  - size: medium
    end_s: 6
    trajectory: {kind: constant_velocity, start_ned_m: [25, -8, -20], velocity_ned_mps: [-1, 1.5, 0]}
expect:
  collided: false
  return_to_mission_within_s: 3
