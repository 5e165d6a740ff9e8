find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the DPD core: every .cpp in tests/dpdCore is one test file.
file(GLOB DPDCORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dpdCore/*.cpp)
add_executable(dpdCoreTests ${DPDCORE_TESTS})
target_link_libraries(dpdCoreTests PRIVATE dpdCore GTest::gtest_main)
target_compile_definitions(dpdCoreTests PRIVATE
  SPHEROIDFOAM_REFERENCE_DATA="${CMAKE_SOURCE_DIR}/../shared/reference-data")
gtest_discover_tests(dpdCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The spheroid runs bitwise the same with either kernel implementation
# (kernelChoice.h): its fingerprint (bench/spheroidFingerprint.cpp) with each.
add_executable(kernelChoiceFingerprint ${CMAKE_SOURCE_DIR}/bench/spheroidFingerprint.cpp)
target_link_libraries(kernelChoiceFingerprint PRIVATE dpdCore)
add_test(NAME unit.kernelChoiceFingerprint
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kernelChoice.sh $<TARGET_FILE:kernelChoiceFingerprint>)
set_tests_properties(unit.kernelChoiceFingerprint PROPERTIES LABELS unit TIMEOUT 120)

# The AVX-512 object of libdpdCore shares no symbol with the portable code.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME unit.avx512Symbols COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/avx512Symbols.sh
    ${CMAKE_BINARY_DIR}/src/dpdCore/CMakeFiles/dpdCore.dir/membraneEdgeAvx512.cpp.o)
  set_tests_properties(unit.avx512Symbols PROPERTIES LABELS unit TIMEOUT 60)
endif()

# Unit tests of the other plain-C++ libraries (tests/<part>/CMakeLists.txt)
foreach(part imagePipeline modelGap)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# OpenFOAM case tests: each tests/cases/<name>.sh, run after ./Allwmake.
# A script that runs on 2 MPI ranks says so in a line "# processors: 2":
# ctest -j 2 then runs it with no other test beside it (PROCESSORS), since
# ranks that wait for each other on oversubscribed cores spend most of the
# run waiting. Threads that do not wait so (the modelGap tests') share.
file(GLOB CASE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.sh)
foreach(script ${CASE_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME case.${name} COMMAND bash ${script})
  file(STRINGS ${script} processorsLine REGEX "^# processors: [0-9]+")
  set(processors 1)
  if(processorsLine)
    string(REGEX REPLACE "^# processors: ([0-9]+).*" "\\1" processors "${processorsLine}")
  endif()
  set_tests_properties(case.${name} PROPERTIES LABELS case TIMEOUT 900
    PROCESSORS ${processors})
endforeach()
