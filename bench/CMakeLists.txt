# Benchmarks: programs that print timings, NOT tests (nothing here is
# registered with CTest, so ./Alltest never runs them). Built when
# SPHEROIDFOAM_BENCH is ON; bench/run_bench.sh configures, builds and runs
# them next to LAMMPS (bench/lammps/run_lammps_bench.sh).
add_executable(dpdFluidBench dpdFluidBench.cpp)
target_link_libraries(dpdFluidBench PRIVATE dpdCore)
# The timed loops live in libdpdCore and use its flags (-O3 -march=x86-64-v2);
# LAMMPS is built with the same flags by run_lammps_bench.sh.
target_compile_options(dpdFluidBench PRIVATE -Wall -Wextra -march=x86-64-v2)

# Steps per second of the paper's spheroid, shell alone and with its core.
add_executable(spheroidBench spheroidBench.cpp)
target_link_libraries(spheroidBench PRIVATE dpdCore)
target_compile_options(spheroidBench PRIVATE -Wall -Wextra -march=x86-64-v2)

# Bitwise fingerprint of the same trajectories (before/after a speed-up).
add_executable(spheroidFingerprint spheroidFingerprint.cpp)
target_link_libraries(spheroidFingerprint PRIVATE dpdCore)
target_compile_options(spheroidFingerprint PRIVATE -Wall -Wextra -march=x86-64-v2)

# CPU time of the shell's construction and of the outline strain per write.
add_executable(setUpBench setUpBench.cpp)
target_link_libraries(setUpBench PRIVATE dpdCore)
target_compile_options(setUpBench PRIVATE -Wall -Wextra -march=x86-64-v2)

# CPU time of the forces between touching shells (contact + adhesion).
add_executable(shellPairBench shellPairBench.cpp)
target_link_libraries(shellPairBench PRIVATE dpdCore)
target_compile_options(shellPairBench PRIVATE -Wall -Wextra -march=x86-64-v2)

# Benchmarks of the other plain-C++ parts (bench/<part>.cmake, each owns its own)
foreach(part imagePipeline modelGap)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
