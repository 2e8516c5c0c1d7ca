# One concern: compiler warnings for every project target (clean under -Wall -Wextra -Wpedantic).
add_library(luding_warnings INTERFACE)
target_compile_options(luding_warnings INTERFACE -Wall -Wextra -Wpedantic)
