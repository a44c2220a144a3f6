extends: empty.yaml
name: aliases
positions: &p
  A: [0, 0]
  B: [10, 0, 1]
robots:
  - &r {name: R1, model: generic_ugv, start: A, battery: 80, base: B}
  - {name: R2, model: generic_ugv, start: [1, 1], yaw: 1.5}
stations:
  - {name: CS1, position: B, fixed_cost: 1, spots: [{name: S1, offset: [1, 0], categories: [ugv], max_rate: 5}]}
missions:
  - {id: M, task: inspectPlace, goals: [B], deadline: 50, owner: CS1, at: 3, expires_at: 90, categories: ugv}
  - {task: deliverSmallSample, goals: [A, B], deadline: 100, owner: R1, assign: R2, emergency: true}
mission_rounds: 3
auction: {allocator: contract_net, bid_latency: [0.01, 0.02], max_reallocations: 3, aging: 0.5}
battery: {check_period: 2, low_threshold: 20, charge_tick: 0.5}
status: {period: 0.5}
run: {max_time: 600}
