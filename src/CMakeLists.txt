# Modules, one-way: cli → io, fit, engine → integrate, analytic → model (docs/architecture.md).
foreach(module model dem analytic integrate engine fit io cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
