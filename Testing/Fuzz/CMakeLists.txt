# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets for every parser SelfSim owns (README "Fuzzing"). The release and asan builds make
# them with a replay main and test them on the seed corpus and the regression inputs
# (fuzz.<Target>). With SELFSIM_FUZZ (preset fuzz: clang, -fsanitize=fuzzer) they are libFuzzer
# fuzzers, and fuzz.<Target> fuzzes for SELFSIM_FUZZ_SECONDS from the corpus and the regressions.
set(selfsim_fuzz_targets FuzzOFF FuzzMeshGate FuzzCurve FuzzLabels FuzzClassifier FuzzGIfTI
  FuzzFreeSurfer FuzzModel FuzzTransform)
set(SELFSIM_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz.* test fuzzes (SELFSIM_FUZZ builds)")

add_library(selfsimFuzzSupport STATIC selfsimFuzz.cxx)
target_link_libraries(selfsimFuzzSupport PUBLIC selfsimTestSupport)
target_include_directories(selfsimFuzzSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(selfsimFuzzSupport PRIVATE
  SELFSIM_FUZZ_MESH="${CMAKE_CURRENT_SOURCE_DIR}/sphere.off")
if (NOT SELFSIM_FUZZ)
  add_library(selfsimFuzzReplay STATIC selfsimFuzzReplay.cxx)
  target_link_libraries(selfsimFuzzReplay PUBLIC selfsimFuzzSupport)
endif ()

foreach (target IN LISTS selfsim_fuzz_targets)
  add_executable(${target} ${target}.cxx)
  set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
  # Inputs that once crashed or hung a target, kept as tests (regressions/<Target>/, when any).
  set(regressions "")
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}")
    set(regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}")
  endif ()
  if (SELFSIM_FUZZ)
    target_link_libraries(${target} PRIVATE selfsimFuzzSupport)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # New inputs go to the build's copy of the corpus; the source corpus and the regressions
    # are read as well.
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus/${target}")
    set(findings "${CMAKE_BINARY_DIR}/fuzz-findings/${target}")
    file(MAKE_DIRECTORY "${work}" "${findings}")
    add_test(NAME fuzz.${target} COMMAND ${target} "-max_total_time=${SELFSIM_FUZZ_SECONDS}"
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "-artifact_prefix=${findings}/"
      "${work}" "${corpus}" ${regressions})
  else ()
    target_link_libraries(${target} PRIVATE selfsimFuzzReplay)
    add_test(NAME fuzz.${target} COMMAND ${target} "${corpus}" ${regressions})
  endif ()
  set_tests_properties(fuzz.${target} PROPERTIES LABELS "fuzz")
endforeach ()
