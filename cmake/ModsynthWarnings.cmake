# Warnings and sanitizers, applied per target through modsynth_set_warnings().
add_library(modsynth_options INTERFACE)
target_compile_options(modsynth_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(MODSYNTH_SANITIZE)
  target_compile_options(modsynth_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(modsynth_options INTERFACE -fsanitize=address,undefined)
endif()

function(modsynth_set_warnings target)
  target_link_libraries(${target} PRIVATE modsynth_options)
endfunction()
