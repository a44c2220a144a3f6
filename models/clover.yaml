# COEX Clover 4 quadrotor (thesis 4.3.2, Tables 6, 7 and 11): PX4 with the
# simulated battery set to 300 s of flight; navigate flies a straight line at 0.8 m/s.
model: clover
category: uav
description: COEX Clover 4 (quadrotor)
urdf: urdf/clover.urdf
motion:
  drive: quadrotor
  max_speed: 0.8            # m/s horizontal
  max_accel: 1.0            # m/s^2
  max_yaw_rate: 1.5         # rad/s
  arrival_tolerance: 0.2    # m
  climb_rate: 0.5           # m/s
  cruise_altitude: 1.5      # m above the floor
battery:
  capacity: 40              # Wh
  charge_rate: 3.57         # %/s
  airborne_drain: 0.333     # %/s of flight (300 s endurance)
atomic_tasks:
  arm:          {action: arm, cost: 1, duration: 1, message: "Arming motors."}
  disarm:       {action: disarm, cost: 1, duration: 1, message: "Disarming motors."}
  takeOff:      {action: take_off, cost_per_m: 1, duration: 10, altitude: 1.5, message: "Taking off."}
  goTo:         {action: fly, estimate_speed: 0.8}
  goToBasis:    {action: fly_home, estimate_speed: 0.8}
  land:         {action: land, cost: 1, duration: 3, message: "Landing."}
  takePicture:  {action: timed, cost: 1, duration: 1, message: "Taking a Picture."}
  chargeBattery: {action: charge, message: "Charging the battery."}
tasks:
  checkPosition: [arm, takeOff, goTo, goToBasis, land]
  inspectArea:
    - arm
    - takeOff
    - {repeat: 5, steps: [goTo, takePicture]}
    - goToBasis
    - land
  takePicture:   [arm, takeOff, goTo, takePicture, goToBasis, land]
  lowBattery:    [arm, takeOff, goTo, land, disarm, chargeBattery, arm, takeOff, goToBasis, land, disarm]
  flightTest:    [arm, takeOff, goTo, land]
  emergencyLanding:
    starts_airborne: true
    steps: [land]
