# Adept Pioneer 3-DX: two-wheel differential drive (thesis 4.3.1.2, Tables 4 and 9).
# It carries the big samples; estimates assume 0.2 m/s, navigation drives at up to 0.32 m/s.
model: p3dx
category: ugv
description: Adept MobileRobots Pioneer 3-DX (differential drive)
urdf: urdf/p3dx.urdf
motion:
  drive: differential
  max_speed: 0.32           # m/s, move_base limit of the original
  max_accel: 0.8            # m/s^2
  max_yaw_rate: 1.2         # rad/s
  arrival_tolerance: 0.2    # m
# The ROS battery simulator of the original drained 0.167 Wh/s of its 84 Wh
# pack while the robot moved, whatever the distance; bids estimate 0.09921 %/m.
# The estimates are wrong by design, as in the thesis: robots run low mid-mission.
battery:
  capacity: 84              # Wh (ROS battery simulator)
  drive_drain_per_m: 0      # %/m
  drive_drain_per_s: 0.199  # %/s while driving (0.167 Wh/s of 84 Wh)
  charge_rate: 3.57         # %/s
atomic_tasks:
  moveBaseGoal:       {action: drive, cost_per_m: 0.09921, estimate_speed: 0.2}
  pickUp:             {action: timed, cost: 1, duration: 2, message: "Picking up Sample."}
  dropOff:            {action: timed, cost: 1, duration: 2, message: "Dropping off Sample."}
  takePicture:        {action: timed, cost: 1, duration: 1, message: "Taking a Picture."}
  chargeBattery:      {action: charge, message: "Charging the battery."}
tasks:
  deliverSmallSample: [moveBaseGoal, pickUp, moveBaseGoal, dropOff]
  deliverBigSample:   [moveBaseGoal, pickUp, moveBaseGoal, dropOff]
  inspectPlace:       [moveBaseGoal, takePicture]
  lowBattery:         [moveBaseGoal, chargeBattery]
