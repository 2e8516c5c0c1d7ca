# integrate/: the GSL odeiv2 event loop and the fixed-step Verlet baseline (docs/integrator.md).
# The only module that uses GSL.
add_library(luding_integrate STATIC
  collide_gsl.cpp gsl_handles.cpp guards.cpp loop.cpp loop_energy.cpp loop_events.cpp loop_locate.cpp
  ode_system.cpp outcome.cpp rigid_body.cpp rigid_body_events.cpp rigid_body_rhs.cpp scaled.cpp tangential.cpp verlet.cpp)
target_include_directories(luding_integrate PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_integrate PUBLIC luding_model PRIVATE PkgConfig::GSL luding_warnings)
