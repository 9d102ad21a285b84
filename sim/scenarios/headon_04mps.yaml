name: headon_04mps
description: Enemy on a head-on collision course closing at 4 m/s while the ally flies its mission without a net.
duration_s: 35
seed: 11
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 2
  mission: [[150, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 4, miss_distance_m: 0, time_to_impact_s: 8}
expect:
  min_separation_m: 3
  collided: false
  max_offboard_entries: 1
  return_to_mission_within_s: 3
