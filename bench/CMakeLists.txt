add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE modsynth::core benchmark::benchmark)
modsynth_set_warnings(kinematics_bench)
