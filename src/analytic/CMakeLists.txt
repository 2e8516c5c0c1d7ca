# analytic/: the exact piecewise-analytic collision solver (closed form per branch, events by
# closed-form crossings or bracketed root finding on it). Depends on model/ only.
add_library(luding_analytic STATIC
  accounting.cpp capture.cpp closed_forms.cpp collide.cpp crossing.cpp oscillator.cpp solver.cpp)
target_include_directories(luding_analytic PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_analytic PUBLIC luding_model PRIVATE luding_warnings)
