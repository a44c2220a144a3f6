# The thesis's first warehouse experiment (section 5.2.3, Tables 11 and 12):
# a COEX Clover UAV inspects the five areas from above while a ROSbot 2.0
# delivers from the corridors to Area02; both start full. CStation1 offers
# the four missions at t = 0. Thesis result (Table 15): 176.5 s.
name: warehouse
seed: 1
world:
  kind: sdf
  file: ../worlds/warehouse/warehouse.sdf

models:
  - ../models/clover.yaml
  - ../models/rosbot2.yaml

robots:
  - {name: Hermes, model: clover, start: UAVBase, battery: 100}
  - {name: Zeus, model: rosbot2, start: [3.5, -9], battery: 100}

# Default spots: Spot1 at (4.5, -9) ugv, Spot2 at (5.5, -9) uav (the UAV's base), Spot3 at (3.5, -9) ugv.
stations:
  - {name: CStation1, position: CStation1}

missions:
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: 380, owner: CStation1, models: [clover]}
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: 380, owner: CStation1, models: [clover]}
  - {task: deliverSmallSample, goals: [Corridor01, Area02], deadline: 100, owner: CStation1, models: [rosbot2]}
  - {task: deliverSmallSample, goals: [Corridor02, Area02], deadline: 100, owner: CStation1, models: [rosbot2]}
