name: headon_12mps
description: Head-on collision course at 12 m/s closing, dead centre (miss distance 0), no net.
duration_s: 30
seed: 13
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 5
  mission: [[250, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 12, miss_distance_m: 0, time_to_impact_s: 4}
expect:
  min_separation_m: 3
  collided: false
  max_offboard_entries: 1
  return_to_mission_within_s: 3
