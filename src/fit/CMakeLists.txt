# fit/: calibration by weighted least squares (docs/fit.md); the only module using NLopt and Eigen.
set(fit_sources parameters.cpp problem.cpp optimizer.cpp uncertainty.cpp diagnostics.cpp fit.cpp)
add_library(luding_fit STATIC ${fit_sources})
target_link_libraries(luding_fit PUBLIC luding_model PRIVATE luding_warnings PkgConfig::NLOPT Eigen3::Eigen)
