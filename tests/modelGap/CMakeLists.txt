# Unit tests of the discrepancy workflow's numerics (src/modelGap), and the
# proof on hidden effects (LABELS hidden: minutes, below).
add_executable(modelGapTests
  modelGapDataTableTest.cpp modelGapSeriesTest.cpp modelGapFitTest.cpp
  modelGapEffectsTest.cpp modelGapWorkflowTest.cpp)
target_link_libraries(modelGapTests PRIVATE modelGap GTest::gtest_main)
target_compile_definitions(modelGapTests PRIVATE
  MODELGAP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(modelGapTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Hidden effects (issue 7, "Proof on hidden effects"): synthetic data
# from a finer shell (642 vertices) with one effect on, another seed, 2 %
# noise and a 4 ms clock offset; the workflow (162-vertex surrogate, fits
# finished on the 642-vertex shell, workflow.h) must name the hidden effect
# and shrink the gap beyond the known noise by at least half; with no hidden
# effect name none. Five effects and the no-effect case, each on its own
# seed, no effect on two (modelGapSynthetic hidden ...), with fewer runs
# per fit than the tutorial (24 surrogate + 8 fine-shell runs). Each test
# uses 2 threads (PROCESSORS 2): 160-180 s of CPU each (measured on the
# shared machine), about 1.5 min wall on 2 free cores, 7 tests about 10 min
# (tutorials/modelGap/README.md has the measured results). Always
# registered (the former option MODELGAP_HIDDEN_TESTS is gone, so a cached
# OFF cannot hide them); `ctest -LE hidden` leaves them out.
foreach(case membraneViscosity:11 coreCompressibility:12 prestress:13
             wallFriction:14 adhesion:15 none:16 none:17)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 effect)
  list(GET parts 1 seed)
  add_test(NAME modelGapHidden.${effect}.seed${seed}
           COMMAND modelGapSynthetic hidden ${effect} -seed ${seed} -threads 2
                   -maxEvaluations 24 -fineEvaluations 8)
  set_tests_properties(modelGapHidden.${effect}.seed${seed} PROPERTIES
    LABELS "hidden" TIMEOUT 600 PROCESSORS 2)
endforeach()
