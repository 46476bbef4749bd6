# bench/: the layers above the pure libraries, bottom up (see README.md for who may use whom).
# Each folder is one library; tools/ holds the programs on top.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(cmdline)   # hgv_cmdline: every program's command line (the one CLI11 user)
add_subdirectory(config)    # hgv_config: the one YAML reader and every loader
add_subdirectory(loop)      # hgv_loop: the closed loop's steps, record and metrics
add_subdirectory(realtime)  # hgv_realtime: scheduler, process set-up, latency log and figures
add_subdirectory(link)      # hgv_link + hgv_link_emulator: the delaying link of netns hosts
add_subdirectory(mil)       # hgv_mil: the model-in-the-loop runner and Monte Carlo
add_subdirectory(report)    # hgv_report: summary, histories, tables, figures, latency.json
if(HGV_BUILD_DDS)
  add_subdirectory(dds)           # hgv_dds: participant, readers, writers, topics
  add_subdirectory(node)          # hgv_node: the participant skeleton every process shares
  add_subdirectory(participants)  # hil_plant_node, hil_controller_node
  add_subdirectory(launcher)      # hgv_launcher + hil_launcher
endif()
add_subdirectory(tools)     # hil_cli, benchmarks, latency benchmark, probes
