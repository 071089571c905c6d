cmake_minimum_required(VERSION 3.25)
project(plenoscene VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every dependency is a Debian 12 package (scripts/install-deps.sh lists them).
# Config packages are found first: OpenVDB's find-module folder also holds
# FindOpenEXR/FindTBB modules that would shadow the config packages.
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB 2021 CONFIG REQUIRED COMPONENTS tbb)
find_package(Imath CONFIG REQUIRED)
find_package(OpenEXR 3 CONFIG REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(Catch2 2 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(PNG REQUIRED)
pkg_check_modules(HEALPIX REQUIRED IMPORTED_TARGET healpix_cxx)
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB 10 REQUIRED COMPONENTS openvdb)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wfloat-conversion)
# Loops over sqrt and over selects between floating-point values vectorize: sqrt sets no
# errno (nothing reads it) and floating-point operations raise no traps (none is enabled).
# Neither option changes a result.
add_compile_options(-fno-math-errno -fno-trapping-math)

add_subdirectory(lib)
add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)
