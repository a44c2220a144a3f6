# The empty scenario with both robots at 33 %: they fall below the 30 % low threshold on their first
# missions and charge at the stations (the distributed tests of a stations node).
extends: ../../scenarios/empty.yaml
robots:
  - {name: Robo0, model: generic_ugv, start: [4, 7], yaw: 0, battery: 33}
  - {name: Robo1, model: generic_ugv, start: [-2, 7], yaw: 0, battery: 33}
