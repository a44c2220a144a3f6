# The batch the browser check opens: both thesis worlds, a reference for every configuration.
seeds: 1-2
sweep:
  allocator: [contract_net, joint]
runs:
  - scenario: ../../../scenarios/hospital.yaml
    sweep: {robots: [2, 4]}
  - scenario: ../../../scenarios/warehouse.yaml
