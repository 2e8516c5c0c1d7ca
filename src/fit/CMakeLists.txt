# fit/: calibration by weighted least squares (docs/fit.md); the only module using NLopt and Eigen.
# The core (parameters … fit) depends on model/ only; targets.cpp adds the engine's forward model
# once engine/ provides collisions.
set(fit_sources parameters.cpp problem.cpp manual.cpp material.cpp advice.cpp profile.cpp nlopt_stage.cpp optimizer.cpp uncertainty.cpp diagnostics.cpp fit.cpp synth.cpp workers.cpp)
set(LUDINGCAL_FIT_TARGETS OFF)
if(TARGET luding_engine AND EXISTS ${PROJECT_SOURCE_DIR}/src/engine/collide.cpp AND TARGET luding_analytic
   AND TARGET luding_integrate)
  list(APPEND fit_sources targets.cpp dem_targets.cpp)
  set(LUDINGCAL_FIT_TARGETS ON)
endif()
add_library(luding_fit STATIC ${fit_sources})
find_package(Threads REQUIRED)
target_link_libraries(luding_fit PUBLIC luding_model Threads::Threads PRIVATE luding_warnings PkgConfig::NLOPT Eigen3::Eigen)
if(LUDINGCAL_FIT_TARGETS)
  target_link_libraries(luding_fit PUBLIC luding_engine luding_dem)
  target_compile_definitions(luding_fit PUBLIC LUDINGCAL_FIT_TARGETS=1)
endif()
