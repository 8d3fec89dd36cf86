# The experiment runner: configs, run plans, episodes (task + teacher + learner on the simulated
# Panda), metrics, result files and summaries (docs/experiments.md).
find_package(Threads REQUIRED)
ilosa_add_library(experiments
  SOURCES
    command_line.cpp
    episode.cpp
    episode_metrics.cpp
    experiment_config.cpp
    json_reader.cpp
    metrics.cpp
    reflex_record.cpp
    result_files.cpp
    run_plan.cpp
    runner.cpp
    runs_table.cpp
    skip_rules.cpp
    slurm_batch.cpp
    slurm_submit.cpp
    teacher_selection.cpp
    timeseries.cpp
    yaml_json.cpp
  PUBLIC_DEPS ilosa::learners ilosa::tasks ilosa::control ilosa::common
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS ilosa::session yaml-cpp Threads::Threads)
