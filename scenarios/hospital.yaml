# The thesis's hospital experiment (section 5.2.2, Tables 9 and 10): a Pioneer
# 3-DX (Afrodite) and a ROSbot 2.0 (Thor) in the meshed hospital world, the
# eight missions of Table 10 offered at t = 0 by CStation1, batteries around
# 60 % to force charging. Bullet backend: paths are planned on the world's
# occupancy grid and costs come from the planned length.
#
# Deadlines: Table 9 says 100 s (deliveries) and 50 s (inspections,
# measurements), but with the robots' 0.2 m/s estimates some missions cannot
# be bid for in that time; the original code used 180 s and 160 s, as here.
# hospital_thesis_deadlines.yaml keeps Table 9's.
name: hospital
seed: 1
world:
  kind: sdf
  file: ../worlds/hospital/hospital.sdf

models:
  - ../models/p3dx.yaml
  - ../models/rosbot2.yaml

robots:
  - {name: Afrodite, model: p3dx, start: [-2, 7], yaw: 0, battery: 60}
  - {name: Thor, model: rosbot2, start: [4, 7], yaw: 0, battery: 60}

stations:
  - {name: CStation1, position: CStation1}
  - {name: CStation2, position: CStation2}

missions:
  - {task: inspectPlace, goals: [BigRoom01], deadline: 160, owner: CStation1}
  - {task: inspectPlace, goals: [BigRoom03], deadline: 160, owner: CStation1}
  - {task: deliverSmallSample, goals: [Room01, Reception], deadline: 180, owner: CStation1}
  - {task: deliverSmallSample, goals: [Room03, Reception], deadline: 180, owner: CStation1}
  - {task: deliverBigSample, goals: [Room02, Storage01], deadline: 180, owner: CStation1}
  - {task: deliverBigSample, goals: [Room04, Storage02], deadline: 180, owner: CStation1}
  - {task: measureTemperature, goals: [Room02], deadline: 160, owner: CStation1}
  - {task: measureTemperature, goals: [Room04], deadline: 160, owner: CStation1}

auction:
  allocator: joint
battery:
  low_threshold: 30
