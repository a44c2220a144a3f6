# The thesis's first warehouse experiment (section 5.2.3, Tables 11 and 12):
# a COEX Clover UAV inspects the five areas from above while a ROSbot 2.0
# delivers from the corridors to Area02; both start full. CStation1 offers
# the four missions at t = 0. Thesis result (Table 15 #1): 176.5 s.
# warehouse_ugv.yaml (Table 15 #2) extends this file and keeps its parameters.
name: warehouse

parameters:
  allocator: {type: choice, default: joint, options: [joint, contract_net], help: "contract_net: the thesis's rule"}
  alpha: {type: number, default: 0.5, min: 0, max: 1, help: "energy weight in a bid's price"}
  battery: {type: number, default: 100, min: 0, max: 100, help: "every robot's battery at the start [%]"}
  deadlines:
    type: choice
    default: table11
    help: "table11: the thesis's Table 11 (deliveries 100 s); original: the original code's (180 s)"
    options:
      table11: {delivery_deadline: 100}
      original: {delivery_deadline: 180}
  speeds:
    type: choice
    default: limits
    help: "limits: the ROSbots drive at their navigation limit; thesis_average: at the 0.2 m/s the thesis measured in Gazebo"
    options:
      limits: {rosbot_speed: 0.5}
      thesis_average: {rosbot_speed: 0.2}
  rosbot_speed: {type: number, default: 0.5, min: 0.05, max: 2, help: "the ROSbot's driving speed [m/s]"}
  delivery_deadline: {type: number, default: 100, min: 1, help: "relative deadline of the deliveries [s]"}
  inspection_deadline: {type: number, default: 380, min: 1, help: "relative deadline of an area inspection [s]"}

world:
  kind: sdf
  file: ../worlds/warehouse/warehouse.sdf

models:
  - ../models/clover.yaml
  - {file: ../models/rosbot2.yaml, motion: {max_speed: $rosbot_speed}}

robots:
  - {name: Hermes, model: clover, start: UAVBase, battery: $battery}
  - {name: Zeus, model: rosbot2, start: [3.5, -9], battery: $battery}

# Default spots: Spot1 at (4.5, -9) ugv, Spot2 at (5.5, -9) uav (the UAV's base), Spot3 at (3.5, -9) ugv.
stations:
  - {name: CStation1, position: CStation1}

missions:
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: $inspection_deadline, owner: CStation1, models: [clover]}
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: $inspection_deadline, owner: CStation1, models: [clover]}
  - {task: deliverSmallSample, goals: [Corridor01, Area02], deadline: $delivery_deadline, owner: CStation1, models: [rosbot2]}
  - {task: deliverSmallSample, goals: [Corridor02, Area02], deadline: $delivery_deadline, owner: CStation1, models: [rosbot2]}

auction:
  allocator: $allocator
  alpha: $alpha

references:
  - {when: {battery: 100}, makespan_s: 176.507, source: "thesis Table 15 #1"}
