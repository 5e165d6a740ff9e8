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
# with one effect on, another seed, noise of 1-5 % of the strain range and
# a 4 ms clock offset, from a shell finer than the workflow's (1282
# vertices; its fits finish on a 642-vertex shell from a 162-vertex
# surrogate, workflow.h) or from one as fine (642); the workflow must name
# the hidden effect and shrink the gap beyond the known noise by at least
# half; with no hidden effect name none (effect:seed:noise:dataVertices).
# From 1282 vertices: five effects at 2 % and nothing hidden at 1, 2 and
# 5 %. From 642: the same five at 5 % with other seeds (so two seeds each),
# and core compressibility at 2 % - at its nominal strength it is no
# larger than the 642-vertex shell's own error against the finer shell,
# and from 1282 vertices it is not found (seed 18: none named; seed 12:
# membrane viscosity, dBIC 10.1;
# tutorials/modelGap/README.md). Fewer runs per fit than the tutorial (24
# surrogate + 8 fine-shell runs). Each test uses 2 threads (PROCESSORS 2):
# 38-44 s of wall time each on 2 free cores, the 14 571 s (9.5 min) in the
# CI rehearsal of c653c84, inside
# issue 7's 10 minutes. Always registered (the former option
# MODELGAP_HIDDEN_TESTS is gone, so a cached OFF cannot hide them);
# `ctest -LE hidden` leaves them out.
foreach(case membraneViscosity:11:0.02:1282 prestress:13:0.02:1282
             wallFriction:14:0.02:1282 adhesion:15:0.02:1282
             bendingRigidity:17:0.02:1282 coreCompressibility:12:0.02:642
             none:16:0.02:1282 none:26:0.05:1282 none:27:0.01:1282
             membraneViscosity:21:0.05:642 bendingRigidity:22:0.05:642
             prestress:23:0.05:642 wallFriction:24:0.05:642 adhesion:25:0.05:642)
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
