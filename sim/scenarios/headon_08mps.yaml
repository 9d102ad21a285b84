name: headon_08mps
description: Head-on collision course at 8 m/s closing, 1 m miss distance, no net.
duration_s: 30
seed: 12
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 4
  mission: [[200, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 8, miss_distance_m: 1, time_to_impact_s: 5}
expect:
  min_separation_m: 3
  collided: false
  max_offboard_entries: 1
  return_to_mission_within_s: 3
