# Unit tests of the discrepancy workflow's numerics (src/modelGap), and the
# proof on hidden effects (LABELS hidden: minutes, below).
add_executable(modelGapTests
  modelGapDataTableTest.cpp modelGapSeriesTest.cpp modelGapFitTest.cpp
  modelGapEffectsTest.cpp modelGapWorkflowTest.cpp modelGapFlowDataTest.cpp
  modelGapDecisionTest.cpp modelGapProfileTest.cpp modelGapExperimentDesignTest.cpp
  modelGapUnexplainedTest.cpp)
target_link_libraries(modelGapTests PRIVATE modelGap GTest::gtest_main)
target_compile_definitions(modelGapTests PRIVATE
  MODELGAP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(modelGapTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Hidden effects: synthetic data with one effect on, another seed, noise
# of 1-5 % of the strain range and a clock offset, from a shell finer than
# the workflow's or from one as fine (workflow.h); the workflow must name
# the hidden effect and shrink the gap beyond the known noise by at least
# half; with no hidden effect name none (effect:seed:noise:dataVertices).
# Core compressibility is tested from the 642-vertex shell only: at its
# nominal strength it is no larger than that shell's own error against the
# finer one (tutorials/modelGap/README.md). Fewer runs per fit than the
# tutorial. Each test runs on one thread, so that `ctest -j 2` runs two
# at once (its 2 threads would share the work less well); `ctest -LE hidden`
# leaves them out. A subset: the naming grid (tutorials/modelGap/
# validation/namingGrid) covers the strengths, noise levels and shells
# (wall friction, adhesion, bending rigidity and prestress at 5 % noise
# from 642 vertices, and no effect at 5 % noise, were CTests until the
# set, with the tests below, passed 10 min of wall time).
foreach(case membraneViscosity:11:0.02:1282 prestress:13:0.02:1282
             wallFriction:14:0.02:1282 adhesion:15:0.02:1282
             bendingRigidity:17:0.02:1282 coreCompressibility:12:0.02:642
             none:16:0.02:1282 none:27:0.01:1282
             membraneViscosity:21:0.05:642)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 effect)
  list(GET parts 1 seed)
  list(GET parts 2 noise)
  list(GET parts 3 dataVertices)
  # two of them also check the strength's interval (profile.h) against
  # the truth; the others leave the interval out (its profile adds runs)
  if(case STREQUAL "membraneViscosity:11:0.02:1282" OR case STREQUAL "bendingRigidity:17:0.02:1282")
    set(interval -checkInterval 1)
  else()
    set(interval -intervals 0)
  endif()
  add_test(NAME modelGapHidden.${effect}.seed${seed}
           COMMAND modelGapSynthetic hidden ${effect} -seed ${seed} -noise ${noise}
                   -dataVertices ${dataVertices} -threads 1 -maxEvaluations 24
                   -fineEvaluations 8 ${interval})
  set_tests_properties(modelGapHidden.${effect}.seed${seed} PROPERTIES
    LABELS "hidden" TIMEOUT 600)
endforeach()

# A weak effect the data cannot tell from another: prestress at 0.4 x its
# nominal strength is as well explained by a stiffer bending (their dBIC
# within the threshold), so the workflow must say "ambiguous" between them,
# name neither (decision.h) and propose the measurement that would separate
# them (experimentDesign.h); the same hidden prestress measured that way
# must then be named (-followDesign 1).
add_test(NAME modelGapHidden.prestress.x0.4.ambiguous
         COMMAND modelGapSynthetic hidden prestress -strength 0.4 -expect ambiguous -followDesign 1 -seed 13
                 -noise 0.02 -dataVertices 1282 -threads 1 -maxEvaluations 24 -fineEvaluations 8
                 -intervals 0)
set_tests_properties(modelGapHidden.prestress.x0.4.ambiguous PROPERTIES
  LABELS "hidden" TIMEOUT 600)

# An effect that is not in the catalogue: the X contacts 20 deg above the
# equator (tiltedContact, modelGapSynthetic.cpp). No candidate closes its
# gap, so the round must say "unexplained", name none, and its hint must
# find the residual antisymmetric along the camera's horizontal, the
# pattern no catalogue effect makes (unexplainedGap.h).
add_test(NAME modelGapHidden.tiltedContact.unexplained
         COMMAND modelGapSynthetic hidden tiltedContact -expect unexplained
                 -expectHint "antisymmetric along the image horizontal u" -seed 13
                 -noise 0.02 -dataVertices 1282 -threads 1 -maxEvaluations 24 -fineEvaluations 8
                 -intervals 0)
set_tests_properties(modelGapHidden.tiltedContact.unexplained PROPERTIES
  LABELS "hidden" TIMEOUT 600)

# Two effects at once (-rounds 2): membrane viscosity and bending rigidity
# hidden together. Round 1 names one, and the gap it leaves is still
# unexplained; round 2 must name the other (each once, in either order).
add_test(NAME modelGapHidden.membraneViscosity+bendingRigidity
         COMMAND modelGapSynthetic hidden membraneViscosity+bendingRigidity -rounds 2 -seed 13
                 -noise 0.02 -dataVertices 1282 -threads 1 -maxEvaluations 24 -fineEvaluations 8
                 -intervals 0)
set_tests_properties(modelGapHidden.membraneViscosity+bendingRigidity PROPERTIES
  LABELS "hidden" TIMEOUT 600)
