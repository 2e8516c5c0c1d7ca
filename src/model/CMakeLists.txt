# model/: the pure force law (<cmath> only; <vector> for the collision result type).
add_library(luding_model STATIC law.cpp switching.cpp check.cpp)
target_include_directories(luding_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_model PRIVATE luding_warnings)
