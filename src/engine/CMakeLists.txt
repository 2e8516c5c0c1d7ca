# engine/: what the commands compute from the model — collision dispatch, curve walker, sweep,
# pull-off — over the exact solver (analytic/), the numerical engines (integrate/) and the DEM
# codes' replays (dem/, closed by the ledger in replay.cpp).
add_library(luding_engine STATIC collide.cpp curve.cpp dem_curve.cpp methods.cpp placement.cpp pool.cpp pull_off.cpp replay.cpp replay_phases.cpp replay_oblique_leapfrog.cpp replay_oblique_vv.cpp sweep.cpp)
target_include_directories(luding_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_engine PUBLIC luding_model luding_dem luding_analytic luding_integrate PRIVATE luding_warnings)
find_package(Threads REQUIRED)
target_link_libraries(luding_engine PUBLIC Threads::Threads)
# The replay's step loop (replay_loop.hpp advance) keeps its local Runner in registers only when
# GCC may scalarize an aggregate that large (its default limit is a few words) and may hoist the
# loop's invariant divisions (no trapping: results are the same IEEE values, only FP exception
# flags are not preserved). liggghts-luding 2.45e5 -> 4.4e5 collisions per CPU s, docs/dialects.md.
set_source_files_properties(replay.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math;$<$<CXX_COMPILER_ID:GNU>:--param=sra-max-scalarization-size-Ospeed=1024>")
