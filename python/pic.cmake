# A Python extension is a shared object, so the static libraries it links must be position
# independent. Sets POSITION_INDEPENDENT_CODE on every static library under `dir` (the modules of
# src/, whichever exist), so a module added there later needs no edit here.
function(ludingcal_position_independent dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY")
      set_property(TARGET ${t} PROPERTY POSITION_INDEPENDENT_CODE ON)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(s ${subdirs})
    ludingcal_position_independent(${s})
  endforeach()
endfunction()
