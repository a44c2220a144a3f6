# The thesis's experiments: Table 14's six hospital configurations (2 and 4
# robots x 8, 16 and 32 missions) and Table 15's two warehouse pairs, for
# both allocators, over five seeds: 80 runs.
#   hemuro batch --sweep-file sweeps/thesis.yaml --out out/thesis
seeds: 1-5
sweep:
  allocator: [contract_net, joint]
runs:
  - scenario: ../scenarios/hospital.yaml
    sweep: {robots: [2, 4], rounds: [1, 2, 4]}
  - scenario: ../scenarios/warehouse.yaml
  - scenario: ../scenarios/warehouse_ugv.yaml
