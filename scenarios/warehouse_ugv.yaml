# The thesis's second warehouse experiment (Table 13): the same four missions
# done by two ROSbots; the UGVs inspect the areas on the ground and return to
# their base (Table 13's last moveBaseGoal). Thesis result (Table 15 #2):
# 317.5 s. The parameters are warehouse.yaml's.
extends: warehouse.yaml
name: warehouse_ugv
models:
  - {file: ../models/rosbot2.yaml, motion: {max_speed: $rosbot_speed}}
robots:
  - {name: Afrodite, model: rosbot2, start: [3.5, -9], battery: $battery}
  - {name: Zeus, model: rosbot2, start: [4.5, -8], battery: $battery}
missions:
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: $inspection_deadline, owner: CStation1}
  - {task: inspectArea, goals: [Area01, Area02, Area03, Area04, Area05], deadline: $inspection_deadline, owner: CStation1}
  - {task: deliverSmallSample, goals: [Corridor01, Area02], deadline: $delivery_deadline, owner: CStation1}
  - {task: deliverSmallSample, goals: [Corridor02, Area02], deadline: $delivery_deadline, owner: CStation1}
references:
  - {when: {battery: 100}, makespan_s: 317.459, source: "thesis Table 15 #2"}
