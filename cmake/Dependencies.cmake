# One concern: the Debian 12 packages ludingcal builds on. No vendored copies, no downloads.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)        # libeigen3-dev
find_package(nlohmann_json 3.11 REQUIRED)          # nlohmann-json3-dev
find_package(CLI11 REQUIRED)                       # libcli11-dev
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)         # libgsl-dev
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)     # libnlopt-cxx-dev (C++ API in nlopt.hpp)
