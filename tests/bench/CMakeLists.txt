# Benchmarks: speed and memory targets live here, never in unit tests. Each builds as
# build/bin/escort-bench-<name>; `make bench` runs them all.
find_package(benchmark REQUIRED)

add_executable(escort-bench-terrain bench_terrain.cpp)
target_link_libraries(escort-bench-terrain PRIVATE escort::core benchmark::benchmark)

add_executable(escort-bench-planner bench_planner.cpp)
target_link_libraries(escort-bench-planner PRIVATE escort::core nlohmann_json::nlohmann_json)

add_executable(escort-bench-mission bench_mission.cpp)
target_link_libraries(escort-bench-mission PRIVATE escort::core nlohmann_json::nlohmann_json)

add_executable(escort-bench-dds bench_dds.cpp)
target_link_libraries(escort-bench-dds PRIVATE escort::app nlohmann_json::nlohmann_json)
add_dependencies(escort-bench-dds escort-launch)
add_dependencies(escort-bench-dds escort-spy)  # --spy

add_executable(escort-bench-study bench_study.cpp)
target_link_libraries(escort-bench-study PRIVATE escort_experiment_runner nlohmann_json::nlohmann_json)
