model: fuzz_uav
category: uav
motion: {drive: quadrotor, max_speed: 2, climb_rate: 0.5, cruise_altitude: 1.5}
battery: {capacity: 40, charge_rate: 2, airborne_drain: 0.3}
atomic_tasks:
  arm: {action: arm, cost: 0.1, duration: 1}
  takeOff: {action: take_off, cost: 0.5, duration: 3, altitude: 1.5}
  goTo: {action: fly, estimate_speed: 1.0}
  takePicture: {action: timed, cost: 0.1, duration: 1}
  goToBasis: {action: fly_home, estimate_speed: 1.0}
  land: {action: land, cost: 0.2, duration: 3}
tasks:
  inspectArea:
    - arm
    - takeOff
    - {repeat: 3, steps: [goTo, {repeat: 2, steps: [takePicture]}]}
    - goToBasis
    - land
  emergencyLanding: {starts_airborne: true, steps: [land]}
