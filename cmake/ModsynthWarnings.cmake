# Warnings and sanitizers, applied per target through modsynth_set_warnings().
add_library(modsynth_options INTERFACE)
target_compile_options(modsynth_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(MODSYNTH_SANITIZE)
  # UB is fatal (not reported and continued), so a test cannot pass over it.
  target_compile_options(modsynth_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  target_link_options(modsynth_options INTERFACE -fsanitize=address,undefined)
  # Under ASan, Eigen allocates with its own aligned wrapper around malloc; the shared
  # libraries we link were built without ASan and free with plain free(). OMPL's
  # projection matrix is filled through the executable's instance of an Eigen template
  # and freed in libompl: a bad free. ASan's malloc gives 16-byte alignment on x86-64
  # (UBSan's alignment check would report otherwise). Every target, so all agree.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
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
