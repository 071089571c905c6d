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
# The Python module (docs/python.md): built by default when Python's headers and pybind11
# are present (python3-dev, pybind11-dev); its tests need python3-numpy and python3-pytest.
# Debian's interpreter first: python3-numpy and python3-pytest install into it, and a python3
# earlier on PATH (pyenv, a virtual environment) may not see them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(PLENOSCENE_PYTHON "Build the Python module plenoscene" ${python_default})
set(PLENOSCENE_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
    "Where cmake --install puts the Python module, under the install prefix (Debian's site folder)")
if(PLENOSCENE_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the layers' static libraries go into the module
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wfloat-conversion)
# Loops over sqrt and over selects between floating-point values vectorize: sqrt sets no
# errno (nothing reads it) and floating-point operations raise no traps (none is enabled).
# Neither option changes a result.
add_compile_options(-fno-math-errno -fno-trapping-math)

add_subdirectory(lib)
add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)
