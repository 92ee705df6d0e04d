# pcl_kinematics: kinematic structure estimation from 3D video (Mukasa et al., IPSJ 2014).
cmake_minimum_required(VERSION 3.16)

# C is enabled because Debian's VTK configuration (pulled in by PCL) needs MPI::MPI_C.
project(pcl_kinematics VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the modules as shared libraries" ON)
option(PCL_KINEMATICS_BUILD_APPS "Build the command-line programs" ON)
option(PCL_KINEMATICS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PCL_KINEMATICS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PCL_KINEMATICS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCL_KINEMATICS_USE_CCACHE "Use ccache when it is installed" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(PclKinematicsOptions)
include(PclKinematicsModule)

# Installed programs find the installed modules next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(Threads REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree surface)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore ImagingCore)

# Where the real captures live (see ../shared/data/README.md); tests skip without them.
set(PCL_KINEMATICS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Folder of the shared real mesh sequences (optional)")

# The modules in dependency order: foundations, the pipeline (Step I topology, Step II
# alignment, Step III kinematics), then the edges (files, test bodies, scoring, pictures).
set(PCL_KINEMATICS_MODULES
  common geodesic topology alignment kinematics io synthetic evaluation visualization)
foreach(module IN LISTS PCL_KINEMATICS_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/modules/${module}/CMakeLists.txt)
    add_subdirectory(modules/${module})
  endif()
endforeach()

if(PCL_KINEMATICS_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps)
endif()

if(PCL_KINEMATICS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PCL_KINEMATICS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

pcl_kinematics_install_package()
