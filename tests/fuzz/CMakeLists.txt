# Fuzz targets for the readers of untrusted files: the scene (TOML), the
# .npy header and the PGM mask. In every build each one replays its committed
# seed corpus (corpus/<reader>/, the scene one with every shipped scene) as a
# quick regression test. In a clang build with -DWAVETANK_FUZZ=ON (the `fuzz`
# preset: build/fuzz) they are libFuzzer programs with ASan + UBSan, run
# for a bounded time by the tests labelled `fuzz` (not in `./wavetank test`);
# a longer run: build/fuzz/tests/fuzz/fuzz_scene -max_total_time=600 DIR.
set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
foreach(reader scene npy pgm)
  set(_seeds ${_corpus}/${reader})
  if(reader STREQUAL "scene")
    list(APPEND _seeds ${PROJECT_SOURCE_DIR}/experiments)
  endif()
  add_executable(fuzz_${reader}_replay fuzz_${reader}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${reader}_replay PRIVATE wavetank::io)
  add_test(NAME fuzz.${reader}.corpus COMMAND fuzz_${reader}_replay ${_seeds})
  set_tests_properties(fuzz.${reader}.corpus PROPERTIES LABELS reliability)
  if(WAVETANK_FUZZ)
    add_executable(fuzz_${reader} fuzz_${reader}.cpp)
    target_link_libraries(fuzz_${reader} PRIVATE wavetank::io)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
    # new inputs go to the build tree's corpus (the first folder), never the source tree's
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${reader})
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME fuzz.${reader} COMMAND fuzz_${reader} -max_total_time=${WAVETANK_FUZZ_SECONDS} -timeout=10
      -rss_limit_mb=2048 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${reader}_ ${_work} ${_seeds})
    set_tests_properties(fuzz.${reader} PROPERTIES LABELS fuzz TIMEOUT 900)
  endif()
endforeach()
