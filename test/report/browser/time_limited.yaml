# The hospital (thesis Table 14 #1) with one more mission, offered after the run's time limit: the run
# stops at its limit with that mission open, long after the robots' last move. Its report must say so,
# compare with no published result, and end its charts at the robots' last event.
extends: ../../../scenarios/hospital.yaml
run: {max_time: 900}
missions:
  - {task: inspectPlace, goals: [BigRoom01], deadline: $inspection_deadline, owner: CStation1}
  - {task: inspectPlace, goals: [BigRoom03], deadline: $inspection_deadline, owner: CStation1}
  - {task: deliverSmallSample, goals: [Room01, Reception], deadline: $delivery_deadline, owner: CStation1}
  - {task: deliverSmallSample, goals: [Room03, Reception], deadline: $delivery_deadline, owner: CStation1}
  - {task: deliverBigSample, goals: [Room02, Storage01], deadline: $delivery_deadline, owner: CStation1}
  - {task: deliverBigSample, goals: [Room04, Storage02], deadline: $delivery_deadline, owner: CStation1}
  - {task: measureTemperature, goals: [Room02], deadline: $inspection_deadline, owner: CStation1}
  - {task: measureTemperature, goals: [Room04], deadline: $inspection_deadline, owner: CStation1}
  - {task: inspectPlace, goals: [Room01], deadline: $inspection_deadline, owner: CStation1, at: 1000}
