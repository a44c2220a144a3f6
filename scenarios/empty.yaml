# The thesis's empty-world experiment (section 5.2.1, Table 8): two generic
# robots, two charging stations, one mission of each kind offered at t = 0 by
# CStation1, on the hospital's named positions without any geometry.
name: empty
seed: 1
world:
  kind: empty

# Hospital positions (AWS RoboMaker hospital frame, floor height), from the reference note.
positions:
  Reception: [0, 2]
  Room01: [10.5, 5.5]
  Room02: [10.5, 10.5]
  Room03: [-10.5, 5.5]
  Room04: [-10.5, 10.5]
  BigRoom01: [3, 12]
  BigRoom02: [0, 14]
  BigRoom03: [-3, 12]
  Storage01: [8, 14]
  Storage02: [-8, 14]
  Stairs01: [5, 18]
  Stairs02: [-5, 18]
  CStation1: [9, 14]
  CStation2: [-9, 14]

models:
  - ../models/generic_ugv.yaml

robots:
  - {name: Robo0, model: generic_ugv, start: [4, 7], yaw: 0, battery: 100}
  - {name: Robo1, model: generic_ugv, start: [-2, 7], yaw: 0, battery: 100}

# Spots default to the original's three around each station: P (ugv), P + (1, 0, 0) (uav), P - (1, 0, 0) (ugv).
stations:
  - {name: CStation1, position: CStation1}
  - {name: CStation2, position: CStation2}

# Table 8, with the goals of Table 10's first round.
missions:
  - {task: deliverSmallSample, goals: [Room01, Reception], deadline: 100, owner: CStation1, at: 0}
  - {task: deliverBigSample, goals: [Room02, Storage01], deadline: 100, owner: CStation1, at: 0}
  - {task: inspectPlace, goals: [BigRoom01], deadline: 50, owner: CStation1, at: 0}
  - {task: measureTemperature, goals: [BigRoom02], deadline: 50, owner: CStation1, at: 0}

# The thesis's protocol timings; every value is in simulated seconds.
auction:
  bid_window: 5
  award_window: 2
  reoffer_interval: 5
  alpha: 0.5
  allocator: joint          # contract_net reproduces the thesis's per-mission decisions
  bid_latency: [0.001, 0.05]
battery:
  check_period: 5
  low_threshold: 30
  charge_bid_window: 5
  charge_award_window: 2
status:
  period: 1
noise:
  speed: 0.05
  duration: 0.1
