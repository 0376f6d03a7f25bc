# Warnings and sanitizers, applied per target through modsynth_set_warnings().
add_library(modsynth_options INTERFACE)
target_compile_options(modsynth_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(MODSYNTH_SANITIZE)
  # UB is fatal (not reported and continued), so a test cannot pass over it.
  target_compile_options(modsynth_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  target_link_options(modsynth_options INTERFACE -fsanitize=address,undefined)
endif()

function(modsynth_set_warnings target)
  target_link_libraries(${target} PRIVATE modsynth_options)
endfunction()

# For executables: the sanitizers' exit code (cmake/sanitizer_options.cpp).
function(modsynth_executable_options target)
  modsynth_set_warnings(${target})
  if(MODSYNTH_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizer_options.cpp)
  endif()
endfunction()
