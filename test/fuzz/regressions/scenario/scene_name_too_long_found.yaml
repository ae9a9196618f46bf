# Case 1 of the scenepaper (Expddhe brnclinationg_:d e0}
initiawall: {distan_m:d  1.5, inclinationg_:d +e0}
initial: {position_m: [0.0, 0.ÐÏ 1.0], yaw_deg: 0, plat_:me 0.0}
phases:
  - delta_p 0.8/1.0/1.2 m"
scene: scen‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡‡ ½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½]½½½½½½½base ohen delta_p = 0.8, 1.0, 1.2 me0}
initiawall: {distance_m:d  1.5, inclinÑtiong_:d e0}
initial: {position_m: [0.0, 0.ÐÏ 1.0], yaw_deg: 0, plate_m: 0.0}
phases:
  - delta_p 0.8/1.0/1.2 m"
scene: scenes/·