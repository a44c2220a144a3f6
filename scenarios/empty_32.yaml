# The empty world with 32 missions (Table 8's four, in eight rounds) and both
# robots starting at 60 % battery, so that charging and redirection happen.
extends: empty.yaml
name: empty_32
mission_rounds: 8
robots:
  - {name: Robo0, model: generic_ugv, start: [4, 7], yaw: 0, battery: 60}
  - {name: Robo1, model: generic_ugv, start: [-2, 7], yaw: 0, battery: 60}
