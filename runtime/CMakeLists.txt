# runtime: assembles a run from a scenario (world, bodies, actors), drives
# simulated or real time, writes the outputs.
hemuro_layer(hemuro_runtime
  SOURCES asset_cache.cpp batch.cpp batch_identity.cpp batch_manifest.cpp batch_merge.cpp batch_plan.cpp batch_table.cpp
          chaos.cpp clock_driver.cpp compare.cpp control_gateway.cpp fleet_setup.cpp interrupt.cpp outputs.cpp parallel.cpp
          prepared_run.cpp resume.cpp run.cpp run_actors.cpp run_control.cpp run_manifest.cpp run_record.cpp run_summary.cpp
          schedule_bound.cpp shards.cpp slurm.cpp work_check.cpp
  DEPENDS hemuro_actors hemuro_optimize hemuro_config hemuro_history hemuro_physics hemuro_protocols hemuro_storage CAF::core
          nlohmann_json::nlohmann_json
          spdlog::spdlog)
# The version a batch's runs and shards record (runtime/batch_identity.hpp).
target_compile_definitions(hemuro_runtime PRIVATE HEMURO_VERSION="${PROJECT_VERSION}")
