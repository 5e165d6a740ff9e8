# Unit tests of the discrepancy workflow's numerics (src/modelGap), and the
# proof on hidden effects (LABELS hidden: minutes, below).
add_executable(modelGapTests
  modelGapDataTableTest.cpp modelGapSeriesTest.cpp modelGapFitTest.cpp
  modelGapEffectsTest.cpp modelGapWorkflowTest.cpp modelGapFlowDataTest.cpp)
target_link_libraries(modelGapTests PRIVATE modelGap GTest::gtest_main)
target_compile_definitions(modelGapTests PRIVATE
  MODELGAP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(modelGapTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Hidden effects (issue 7, "Proof on hidden effects"): synthetic data
# from a finer shell (642 vertices) with one effect on, another seed, noise
# of 1-5 % of the strain range and a 4 ms clock offset; the workflow
# (162-vertex surrogate, fits finished on the 642-vertex shell, workflow.h)
# must name the hidden effect and shrink the gap beyond the known noise by
# at least half; with no hidden effect name none. Five effects on two
# seeds each, at 2 % and at 5 % noise, and the no-effect case on three
# seeds at 1, 2 and 5 % (effect:seed:noise:dataVertices), with fewer runs
# per fit than the tutorial (24 surrogate + 8 fine-shell runs). Each test
# uses 2 threads (PROCESSORS 2): 39-44 s of wall time each on 2 free
# cores, the 13 8.4 min in the CI rehearsal, inside issue 7's 10 minutes (so data from the
# 1282-vertex shell, tutorials/modelGap/README.md, are not among them).
# Always registered (the former option MODELGAP_HIDDEN_TESTS is gone, so a
# cached OFF cannot hide them); `ctest -LE hidden` leaves them out.
foreach(case membraneViscosity:11:0.02:642 coreCompressibility:12:0.02:642
             prestress:13:0.02:642 wallFriction:14:0.02:642 adhesion:15:0.02:642
             none:16:0.02:642
             membraneViscosity:21:0.05:642 coreCompressibility:22:0.05:642
             prestress:23:0.05:642 wallFriction:24:0.05:642 adhesion:25:0.05:642
             none:26:0.05:642 none:27:0.01:642)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 effect)
  list(GET parts 1 seed)
  list(GET parts 2 noise)
  list(GET parts 3 dataVertices)
  add_test(NAME modelGapHidden.${effect}.seed${seed}
           COMMAND modelGapSynthetic hidden ${effect} -seed ${seed} -noise ${noise}
                   -dataVertices ${dataVertices} -threads 2 -maxEvaluations 24
                   -fineEvaluations 8)
  set_tests_properties(modelGapHidden.${effect}.seed${seed} PROPERTIES
    LABELS "hidden" TIMEOUT 600 PROCESSORS 2)
endforeach()
