# The thesis's second warehouse experiment (Table 13): the same four missions
# done by two ROSbots; the UGVs inspect the areas on the ground and return to
# their base (Table 13's last moveBaseGoal). Thesis result (Table 15): 317.5 s.
extends: warehouse.yaml
name: warehouse_ugv
models:
  - ../models/rosbot2.yaml
robots:
  - {name: Afrodite, model: rosbot2, start: [3.5, -9], battery: 100}
  - {name: Zeus, model: rosbot2, start: [4.5, -8], battery: 100}
missions:
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: 380, owner: CStation1}
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: 380, owner: CStation1}
  - {task: deliverSmallSample, goals: [Corridor01, Area02], deadline: 100, owner: CStation1}
  - {task: deliverSmallSample, goals: [Corridor02, Area02], deadline: 100, owner: CStation1}
