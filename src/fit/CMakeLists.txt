# fit/: calibration by weighted least squares (docs/fit.md); the only module using NLopt and Eigen.
# The core (parameters … fit) depends on model/ only; targets.cpp and dem_targets.cpp are the
# forward models on engine/ collisions and dem/ replays; mechanism.cpp reads an exact trajectory.
set(fit_sources parameters.cpp problem.cpp manual.cpp material.cpp advice.cpp profile.cpp nlopt_stage.cpp optimizer.cpp multifidelity.cpp
                uncertainty.cpp diagnostics.cpp fit.cpp synth.cpp targets.cpp dem_targets.cpp
                mechanism.cpp friction.cpp)
list(APPEND fit_sources joint.cpp)  # several pairs as one fit (issue 20 `shared`)
add_library(luding_fit STATIC ${fit_sources})
find_package(Threads REQUIRED)
target_link_libraries(luding_fit PUBLIC luding_model luding_engine luding_dem Threads::Threads PRIVATE luding_warnings
                                        PkgConfig::NLOPT Eigen3::Eigen)
