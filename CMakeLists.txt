# The parts of spheroidFoam that build with CMake: the DPD core library
# (plain C++17 + Eigen, no OpenFOAM), its GoogleTest unit tests, the
# benchmarks, and the CTest registration of the OpenFOAM case tests.
# OpenFOAM code is built by wmake (./Allwmake), which calls this first.
cmake_minimum_required(VERSION 3.16)
project(spheroidFoam CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# The build tree's programs (tests, benchmarks) load the build tree's
# libraries even where LD_LIBRARY_PATH (OpenFOAM's environment) names an
# older installed copy: DT_RPATH, which precedes LD_LIBRARY_PATH, instead
# of DT_RUNPATH, which does not.
add_link_options("LINKER:--disable-new-dtags")
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(src/dpdCore)

# Further plain-C++ libraries, each with its own CMakeLists.txt
foreach(part imagePipeline modelGap)
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/${part}/CMakeLists.txt)
    add_subdirectory(src/${part})
  endif()
endforeach()

# Validation programs (published data): not tests, rerun by hand or tutorials.
add_executable(rbcStretchingRun validation/rbcStretching/rbcStretchingRun.cpp)
target_link_libraries(rbcStretchingRun PRIVATE dpdCore)
target_compile_options(rbcStretchingRun PRIVATE -Wall -Wextra)
target_compile_definitions(rbcStretchingRun PRIVATE
  SPHEROIDFOAM_REFERENCE_DATA="${CMAKE_SOURCE_DIR}/../shared/reference-data")

option(SPHEROIDFOAM_TESTS "Build and register the tests" ON)
if(SPHEROIDFOAM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(SPHEROIDFOAM_BENCH "Build the benchmarks" ON)
if(SPHEROIDFOAM_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
