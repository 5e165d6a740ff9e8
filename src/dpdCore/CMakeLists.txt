# libdpdCore: every .cpp in this folder. One physical term per file.
file(GLOB DPDCORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dpdCore SHARED ${DPDCORE_SOURCES})
target_include_directories(dpdCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dpdCore PUBLIC Eigen3::Eigen)
target_compile_options(dpdCore PRIVATE -Wall -Wextra -march=x86-64-v2
  # no FMA contraction in the kernels chosen at run time (cellHits.h)
  -ffp-contract=off)
# Installed next to the OpenFOAM libraries of this project, which link it.
if(DEFINED ENV{FOAM_USER_LIBBIN})
  install(TARGETS dpdCore LIBRARY DESTINATION $ENV{FOAM_USER_LIBBIN})
endif()
# The membrane's eight-edge pass: this file only, run where the CPU has
# AVX-512 (kernelChoice.h; its lane type has internal linkage). Eigen
# requires -mfma beside -mavx512f; -ffp-contract=off above keeps FMA out
# of our arithmetic.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/membraneEdgeAvx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512vl;-mavx512dq;-mfma")
endif()
