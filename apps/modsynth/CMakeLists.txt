add_executable(modsynth main.cpp console.cpp signals.cpp check_command.cpp synth_command.cpp shard_command.cpp verify_command.cpp
               gen_tasks_command.cpp
               batch_command.cpp)
target_link_libraries(modsynth PRIVATE modsynth::core CLI11::CLI11 fmt::fmt)
modsynth_executable_options(modsynth)
