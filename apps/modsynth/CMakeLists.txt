add_executable(modsynth main.cpp check_command.cpp synth_command.cpp)
target_link_libraries(modsynth PRIVATE modsynth::core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
modsynth_set_warnings(modsynth)
