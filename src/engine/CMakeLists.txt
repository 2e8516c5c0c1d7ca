# engine/: what the commands compute from the model — collision dispatch, curve walker, sweep,
# pull-off — over the exact solver (analytic/), the numerical engines (integrate/) and the DEM
# codes' replays (dem/, closed by the ledger in replay.cpp).
add_library(luding_engine STATIC collide.cpp curve.cpp dem_curve.cpp methods.cpp placement.cpp pull_off.cpp replay.cpp replay_oblique_leapfrog.cpp sweep.cpp)
target_include_directories(luding_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_engine PUBLIC luding_model luding_dem luding_analytic luding_integrate PRIVATE luding_warnings)
find_package(Threads REQUIRED)
target_link_libraries(luding_engine PUBLIC Threads::Threads)
