# Husarion ROSbot 2.0: 4x4 skid steer (thesis 4.3.1.1, Tables 4, 9 and 13).
# Estimates assume 0.2 m/s (the thesis's measured average); navigation drives at up to 0.5 m/s.
model: rosbot2
category: ugv
description: Husarion ROSbot 2.0 (skid steer)
urdf: urdf/rosbot2.urdf
motion:
  drive: skid_steer
  max_speed: 0.5            # m/s, move_base limit of the original
  max_accel: 1.0            # m/s^2
  max_yaw_rate: 1.5         # rad/s
  arrival_tolerance: 0.2    # m
# The ROS battery simulator of the original drained 0.167 Wh/s of its 84 Wh
# pack while the robot moved, whatever the distance; bids estimate 0.09921 %/m.
# The estimates are wrong by design, as in the thesis: robots run low mid-mission.
battery:
  capacity: 84              # Wh (ROS battery simulator)
  drive_drain_per_m: 0      # %/m
  drive_drain_per_s: 0.199  # %/s while driving (0.167 Wh/s of 84 Wh)
  charge_rate: 3.57         # %/s (3 Wh/s of 84 Wh: about 28 s from empty to full)
atomic_tasks:
  moveBaseGoal:       {action: drive, cost_per_m: 0.09921, estimate_speed: 0.2}
  goToBasis:          {action: drive_home, cost_per_m: 0.09921, estimate_speed: 0.2}
  pickUp:             {action: timed, cost: 1, duration: 2, message: "Picking up Sample."}
  dropOff:            {action: timed, cost: 1, duration: 2, message: "Dropping off Sample."}
  measureTemperature: {action: timed, cost: 1, duration: 1, message: "Measuring the Temperature."}
  takePicture:        {action: timed, cost: 1, duration: 1, message: "Taking a Picture."}
  chargeBattery:      {action: charge, message: "Charging the battery."}
tasks:
  deliverSmallSample: [moveBaseGoal, pickUp, moveBaseGoal, dropOff]
  inspectPlace:       [moveBaseGoal, takePicture]
  measureTemperature: [moveBaseGoal, measureTemperature]
  lowBattery:         [moveBaseGoal, chargeBattery]
  # Table 13: the UGV's stand-in for the UAV's area inspection, back to its base at the end.
  inspectArea:
    - {repeat: 5, steps: [moveBaseGoal, takePicture]}
    - goToBasis
