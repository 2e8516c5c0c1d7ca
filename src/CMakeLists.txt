# Modules, one-way: cli → app → io, fit, engine → integrate, analytic → model; dem → model
# (docs/architecture.md).
foreach(module model dem analytic integrate engine fit io app cli)
  add_subdirectory(${module})
endforeach()
