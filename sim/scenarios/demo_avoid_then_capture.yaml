name: demo_avoid_then_capture
description: >
  The default run (make run). The ally flies its mission without a net and meets an enemy on a
  head-on collision course at 9 m/s closing: kestrel takes over, avoids, hands back. A net is
  fitted at 22 s and a second enemy crosses ahead: kestrel intercepts and captures it.
  (Trajectories are functions of scenario time from 0; start_s/end_s say when an enemy exists.)
duration_s: 60
seed: 7
net_attach_s: 22
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 4
  mission: [[80, 0, -20], [80, 120, -20]]
enemies:
  - size: medium
    end_s: 20
    trajectory: {kind: collision, closing_speed_mps: 9, miss_distance_m: 0, time_to_impact_s: 5}
  - size: medium
    start_s: 26
    trajectory: {kind: constant_velocity, start_ned_m: [71.6, 71, -20], velocity_ned_mps: [0.4, -1.0, 0]}
expect:
  min_separation_m: 3
  captured: true
  max_offboard_entries: 2
