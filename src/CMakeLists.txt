# Modules, one-way: cli → io, fit, engine → integrate, analytic → model; dem → model
# (docs/architecture.md).
foreach(module model dem analytic integrate engine fit io cli)
  add_subdirectory(${module})
endforeach()
