# The generic robot of the thesis's empty world (section 5.1.1, Tables 1 and 2):
# software-simulated, goTo at 1.0 m/s with a unicycle controller, 0.1 m arrival.
model: generic_ugv
category: ugv
description: Generic simulated UGV of the empty-world experiment
urdf: urdf/generic_ugv.urdf
motion:
  drive: unicycle
  max_speed: 1.0            # m/s
  max_accel: 2.0            # m/s^2
  max_yaw_rate: 2.0         # rad/s
  arrival_tolerance: 0.1    # m
battery:
  capacity: 84              # Wh
  charge_rate: 10           # %/s (the original's +1 % per 100 ms)
atomic_tasks:
  goTo:               {action: drive, cost_per_m: 0.39683, estimate_speed: 1.0}
  pickUp:             {action: timed, cost: 1, duration: 2, message: "Picking up Sample."}
  dropOff:            {action: timed, cost: 1, duration: 2, message: "Dropping off Sample."}
  measureTemperature: {action: timed, cost: 1, duration: 1, message: "Measuring the Temperature."}
  takePicture:        {action: timed, cost: 1, duration: 1, message: "Taking a Picture."}
  chargeBattery:      {action: charge, message: "Charging the battery."}
tasks:
  deliverSmallSample: [goTo, pickUp, goTo, dropOff]
  deliverBigSample:   [goTo, pickUp, goTo, dropOff]
  inspectPlace:       [goTo, takePicture]
  measureTemperature: [goTo, measureTemperature]
  lowBattery:         [goTo, chargeBattery]
