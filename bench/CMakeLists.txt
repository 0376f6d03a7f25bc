add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE modsynth::core benchmark::benchmark)
modsynth_set_warnings(kinematics_bench)

add_executable(parallel_bench parallel_bench.cpp)
target_link_libraries(parallel_bench PRIVATE modsynth::core benchmark::benchmark)
target_include_directories(parallel_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/synth)  # parallel.hpp is internal to synth
modsynth_set_warnings(parallel_bench)
