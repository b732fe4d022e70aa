# tools: the user-facing programs around the mission.
add_executable(escort-map src/escort_map.cpp)
target_link_libraries(escort-map PRIVATE escort::app)

# The tools' DDS adapter (IDL <-> JSON) and the one table of topics (topic_table.hpp) that
# escort-spy's commands and its recorder share.
add_library(escort_tools_convert STATIC src/convert.cpp src/topic_table.cpp)
target_include_directories(escort_tools_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(escort_tools_convert PUBLIC escort::wire nlohmann_json::nlohmann_json)

# escort-spy record / play / echo --from (spy_record*.cpp): SQLite recordings that carry the IDL
# they were made with (idl/escort.idl, embedded; a change of the IDL reconfigures).
find_package(SQLite3 REQUIRED)
set(ESCORT_IDL_FILE ${PROJECT_SOURCE_DIR}/idl/escort.idl)
file(READ ${ESCORT_IDL_FILE} ESCORT_IDL_TEXT)
configure_file(src/escort_idl_text.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/escort_idl_text.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ESCORT_IDL_FILE})
add_library(escort_spy_record STATIC src/spy_record.cpp src/spy_record_db.cpp)
target_include_directories(escort_spy_record PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(escort_spy_record PUBLIC escort_tools_convert escort::app PRIVATE SQLite::SQLite3)

# escort-spy's --filter expressions: no DDS, unit-tested on their own (tests/unit/tools).
add_library(escort_spy_filter STATIC src/spy_filter.cpp src/spy_map_render.cpp)
target_include_directories(escort_spy_filter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(escort_spy_filter PUBLIC nlohmann_json::nlohmann_json PRIVATE escort_options)

# escort-spy: one source per command family (spy_*.cpp); a new subcommand is a row in escort_spy.cpp.
set(ESCORT_SPY_SOURCES
  src/escort_spy.cpp src/spy_command.cpp src/spy_topics.cpp src/spy_echo.cpp src/spy_discovery.cpp
  src/spy_list.cpp src/spy_rate.cpp src/spy_robots.cpp src/spy_map.cpp src/spy_term.cpp src/spy_record_hook.cpp)
add_executable(escort-spy ${ESCORT_SPY_SOURCES})
target_link_libraries(escort-spy PRIVATE escort_tools_convert escort_spy_filter escort_spy_record escort::app)

add_executable(escort-sim src/escort_sim.cpp)
target_link_libraries(escort-sim PRIVATE escort::app escort::video nlohmann_json::nlohmann_json)

add_executable(escort-launch src/escort_launch.cpp src/launcher.cpp)
target_link_libraries(escort-launch PRIVATE escort::wire escort::app nlohmann_json::nlohmann_json)
# The launcher starts these from its own directory.
add_dependencies(escort-launch escort-world escort-convoy escort-scout)

add_executable(escort-ctl src/escort_ctl.cpp)
target_link_libraries(escort-ctl PRIVATE escort::wire escort::app nlohmann_json::nlohmann_json)

install(TARGETS escort-map escort-spy escort-sim escort-launch escort-ctl)
# escort-pki (scripts/, DDS Security's key material): beside the programs in the build and install trees.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts/escort-pki ${CMAKE_BINARY_DIR}/bin/escort-pki SYMBOLIC)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/escort-pki TYPE BIN)

# escort-experiment: the paper's studies (section V) on worker processes, their CSV files and figures.
# The runner is a library so that escort-bench-study (tests/bench) times the same code.
add_library(escort_experiment_runner STATIC
  src/escort_experiment_spec.cpp src/escort_experiment_csv.cpp src/escort_experiment_runner.cpp
  src/escort_experiment_summary.cpp)
target_include_directories(escort_experiment_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(escort_experiment_runner PUBLIC escort::app PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
add_executable(escort-experiment src/escort_experiment.cpp src/escort_experiment_plot.cpp)
target_link_libraries(escort-experiment PRIVATE escort_experiment_runner escort::app yaml-cpp nlohmann_json::nlohmann_json)
install(TARGETS escort-experiment)

# escort-view: the mission live in a window; OpenCV's highgui (and the GUI stack it loads) is
# linked into this program only.
find_library(ESCORT_OPENCV_highgui_LIBRARY opencv_highgui REQUIRED)
add_executable(escort-view src/escort_view.cpp src/view_state.cpp src/view_draw.cpp)
target_link_libraries(escort-view PRIVATE escort::wire escort::app escort::opencv_imgcodecs
  ${ESCORT_OPENCV_highgui_LIBRARY} nlohmann_json::nlohmann_json)
install(TARGETS escort-view)
