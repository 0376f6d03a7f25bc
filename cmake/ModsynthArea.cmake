# modsynth_area(NAME SOURCES ... [AREAS lower areas ...] [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
#
# One static library per area (docs/ARCHITECTURE.md, "Layers"). Each area sees only its
# own headers and those of the areas it links: its include root is a folder in the build
# tree holding one link, modsynth/NAME -> include/modsynth/NAME. An #include of an area
# that is not below it in the layers therefore fails to compile.
function(modsynth_area name)
  cmake_parse_arguments(A "" "" "SOURCES;AREAS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(root ${PROJECT_BINARY_DIR}/area_include/${name})
  file(MAKE_DIRECTORY ${root}/modsynth)
  if(NOT EXISTS ${root}/modsynth/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/modsynth/${name} ${root}/modsynth/${name} SYMBOLIC)
  endif()
  add_library(modsynth_${name} STATIC ${A_SOURCES})
  add_library(modsynth::${name} ALIAS modsynth_${name})
  target_include_directories(modsynth_${name} PUBLIC $<BUILD_INTERFACE:${root}>)
  foreach(area IN LISTS A_AREAS)
    target_link_libraries(modsynth_${name} PUBLIC modsynth_${area})
  endforeach()
  target_link_libraries(modsynth_${name} PUBLIC ${A_PUBLIC_LIBS} PRIVATE ${A_PRIVATE_LIBS})
  modsynth_set_warnings(modsynth_${name})
  set_property(GLOBAL APPEND PROPERTY MODSYNTH_AREAS ${name})
endfunction()
