# Modules, one-way: cli → io, fit, engine → integrate, analytic → model (docs/architecture.md).
foreach(module model analytic integrate engine fit io cli)
  add_subdirectory(${module})
endforeach()
