# The numerics of the discrepancy workflow (issue 7): plain C++17 on the DPD
# core and NLopt (Debian libnlopt-cxx-dev), no OpenFOAM. The OpenFOAM driver
# applications/utilities/modelGap/spheroidModelGap links this library.
find_package(Threads REQUIRED)
find_library(NLOPT_LIBRARY NAMES nlopt REQUIRED)
find_path(NLOPT_INCLUDE_DIR nlopt.hpp REQUIRED)

file(GLOB MODELGAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER MODELGAP_SOURCES EXCLUDE REGEX ".*/modelGap(Synthetic|SyntheticModes|ShellConvergence)\\.cpp$")
add_library(modelGap SHARED ${MODELGAP_SOURCES})
target_include_directories(modelGap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${NLOPT_INCLUDE_DIR})
target_link_libraries(modelGap PUBLIC dpdCore ${NLOPT_LIBRARY} Threads::Threads)
target_compile_options(modelGap PRIVATE -Wall -Wextra)
# Installed to the platform's folders of etc/bashrc (from the environment)
if(DEFINED ENV{FOAM_USER_LIBBIN})
  install(TARGETS modelGap LIBRARY DESTINATION $ENV{FOAM_USER_LIBBIN})
endif()

# Synthetic "measured" data with a hidden effect, and the whole workflow on
# a data file, without OpenFOAM (tests, tutorials, quick studies).
add_executable(modelGapSynthetic ${CMAKE_CURRENT_SOURCE_DIR}/modelGapSynthetic.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/modelGapSyntheticModes.cpp)
target_link_libraries(modelGapSynthetic PRIVATE modelGap)
target_compile_options(modelGapSynthetic PRIVATE -Wall -Wextra)
if(DEFINED ENV{FOAM_USER_APPBIN})
  install(TARGETS modelGapSynthetic RUNTIME DESTINATION $ENV{FOAM_USER_APPBIN})
endif()

# The shell's resolution study (tutorials/modelGap/README.md)
add_executable(modelGapShellConvergence ${CMAKE_CURRENT_SOURCE_DIR}/modelGapShellConvergence.cpp)
target_link_libraries(modelGapShellConvergence PRIVATE modelGap)
target_compile_options(modelGapShellConvergence PRIVATE -Wall -Wextra)
