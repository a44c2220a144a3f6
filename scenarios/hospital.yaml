# The thesis's hospital experiment (section 5.2.2, Tables 9, 10 and 14): Pioneer
# 3-DX and ROSbot 2.0 robots in the meshed hospital world, rounds of Table 10's
# eight missions offered at t = 0 by CStation1, batteries at 60 % to force
# charging. Bullet backend: paths are planned on the world's occupancy grid
# and costs come from the planned length.
#
# Table 14's six configurations are `--set robots=2|4 --set rounds=1|2|4`
# (8, 16 and 32 missions); `hemuro batch --sweep-file sweeps/thesis.yaml` runs them all.
#
# Deadlines: Table 9 says 100 s (deliveries) and 50 s (inspections,
# measurements), but with the robots' 0.2 m/s estimates some missions cannot
# be bid for in that time; the original code used 180 s and 160 s, the
# default here. `--set deadlines=table9` runs Table 9's.
name: hospital

parameters:
  robots: {type: int, default: 2, min: 1, max: 4, help: "robots in the fleet, the first N of the list below (Table 14: 2 or 4)"}
  rounds: {type: int, default: 1, min: 1, max: 1000, help: "rounds of Table 10's eight missions (Table 14: 1, 2, 4)"}
  battery: {type: number, default: 60, min: 0, max: 100, help: "every robot's battery at the start [%]"}
  allocator: {type: choice, default: joint, options: [joint, contract_net, ssi], help: "contract_net: the thesis's rule; ssi: sequential single-item, scarce missions first"}
  queue: {type: int, default: 1, min: 1, max: 10, help: "missions a robot may hold (running and queued); 1: the thesis's rule"}
  offer_to: {type: string, default: auto, help: "calls go to the k best candidates; 0: to every robot (the thesis); auto: every robot in fleets of up to 16, else the 8 best"}
  alpha: {type: number, default: 0.5, min: 0, max: 1, help: "energy weight in a bid's price"}
  auction_pace:
    type: choice
    default: thesis
    help: "thesis: a mission nobody took is offered again after 5 s and every bid window runs its full 5 s; responsive: again after 1 s, and a round closes once every robot called has answered"
    options:
      thesis: {reoffer_interval: 5, close_when_answered: false}
      responsive: {reoffer_interval: 1, close_when_answered: true}
  reoffer_interval: {type: number, default: 5, min: 0.1, max: 600, help: "seconds before a mission nobody took is offered again"}
  close_when_answered: {type: bool, default: false, help: "close a round once every robot called has answered"}
  estimates: {type: choice, default: thesis, options: [thesis, calibrated], help: "thesis: the models' estimate speeds and energy costs (wrong by design); calibrated: the speed limits and the batteries' drain, and charging between missions"}
  deadlines:
    type: choice
    default: original
    help: "table9: the thesis's Table 9 (100 s / 50 s); original: the original code's (180 s / 160 s)"
    options:
      table9: {delivery_deadline: 100, inspection_deadline: 50}
      original: {delivery_deadline: 180, inspection_deadline: 160}
  speeds:
    type: choice
    default: limits
    help: "limits: the UGVs drive at their navigation limits; thesis_average: at the 0.2 m/s the thesis measured in Gazebo"
    options:
      limits: {p3dx_speed: 0.32, rosbot_speed: 0.5}
      thesis_average: {p3dx_speed: 0.2, rosbot_speed: 0.2}
  p3dx_speed: {type: number, default: 0.32, min: 0.05, max: 2, help: "the Pioneer 3-DX's driving speed [m/s]"}
  rosbot_speed: {type: number, default: 0.5, min: 0.05, max: 2, help: "the ROSbot's driving speed [m/s]"}
  delivery_deadline: {type: number, default: 180, min: 1, help: "relative deadline of the deliveries [s]"}
  inspection_deadline: {type: number, default: 160, min: 1, help: "relative deadline of inspections and measurements [s]"}

world:
  kind: sdf
  file: ../worlds/hospital/hospital.sdf

models:
  - {file: ../models/p3dx.yaml, motion: {max_speed: $p3dx_speed}}
  - {file: ../models/rosbot2.yaml, motion: {max_speed: $rosbot_speed}}

# In the thesis's order: its 2-robot runs used Afrodite and Thor, its 4-robot runs all four.
robot_count: $robots
robots:
  - {name: Afrodite, model: p3dx, start: [-2, 7], yaw: 0, battery: $battery}
  - {name: Thor, model: rosbot2, start: [4, 7], yaw: 0, battery: $battery}
  - {name: Athena, model: p3dx, start: [2, 7], yaw: 0, battery: $battery}
  - {name: Zeus, model: rosbot2, start: [-4, 7], yaw: 0, battery: $battery}

stations:
  - {name: CStation1, position: CStation1}
  - {name: CStation2, position: CStation2}

mission_rounds: $rounds
missions:
  - {task: inspectPlace, goals: [BigRoom01], deadline: $inspection_deadline, owner: CStation1}
  - {task: inspectPlace, goals: [BigRoom03], deadline: $inspection_deadline, owner: CStation1}
  - {task: deliverSmallSample, goals: [Room01, Reception], deadline: $delivery_deadline, owner: CStation1}
  - {task: deliverSmallSample, goals: [Room03, Reception], deadline: $delivery_deadline, owner: CStation1}
  - {task: deliverBigSample, goals: [Room02, Storage01], deadline: $delivery_deadline, owner: CStation1}
  - {task: deliverBigSample, goals: [Room04, Storage02], deadline: $delivery_deadline, owner: CStation1}
  - {task: measureTemperature, goals: [Room02], deadline: $inspection_deadline, owner: CStation1}
  - {task: measureTemperature, goals: [Room04], deadline: $inspection_deadline, owner: CStation1}

auction:
  allocator: $allocator
  queue: $queue
  offer_to: $offer_to
  alpha: $alpha
  reoffer_interval: $reoffer_interval
  close_when_answered: $close_when_answered
  estimates: $estimates
battery:
  low_threshold: 30

# Table 14: the duration of one Gazebo run of each configuration, in real time.
references:
  - {when: {robots: 2, rounds: 1, battery: 60}, makespan_s: 408.856, source: "thesis Table 14 #1"}
  - {when: {robots: 2, rounds: 2, battery: 60}, makespan_s: 841.346, source: "thesis Table 14 #2"}
  - {when: {robots: 2, rounds: 4, battery: 60}, makespan_s: 1519.02, source: "thesis Table 14 #3"}
  - {when: {robots: 4, rounds: 1, battery: 60}, makespan_s: 311.471, source: "thesis Table 14 #4"}
  - {when: {robots: 4, rounds: 2, battery: 60}, makespan_s: 468.589, source: "thesis Table 14 #5"}
  - {when: {robots: 4, rounds: 4, battery: 60}, makespan_s: 854.497, source: "thesis Table 14 #6"}
