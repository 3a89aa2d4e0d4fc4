# The fuzz targets (docs/fuzzing.md). Each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput and
# has a stored corpus in corpus/<name>/ (seeds and every fixed finding's input).
#
# With ISOTRACE_FUZZ (the `fuzz` preset, clang): a libFuzzer executable fuzz_<name> per target
# and a CTest test `fuzz.<name>` that fuzzes it for a bounded slice, starting from the stored
# corpus, so CI exercises every target. New inputs go to a scratch folder in the build tree; the
# stored corpus is only read. scripts/fuzz.sh runs the longer campaigns.
#
# In every other build: the same target linked with replay_main.cpp, and a CTest test
# `fuzz_replay.<name>` that runs the stored corpus through it once, so a fixed finding stays
# fixed under GCC and the asan preset too.

# isotrace_fuzz_target(NAME SECONDS s [DICT file] [MAX_LEN bytes] [SEEDS dir...] LIBS ...)
#   SEEDS: more corpus folders, relative to the repository root (read recursively).
function(isotrace_fuzz_target name)
  cmake_parse_arguments(F "" "SECONDS;DICT;MAX_LEN" "SEEDS;LIBS" ${ARGN})
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 4096)
  endif()
  set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  foreach(dir ${F_SEEDS})
    list(APPEND corpus "${PROJECT_SOURCE_DIR}/${dir}")
  endforeach()
  if(ISOTRACE_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(scratch "${CMAKE_CURRENT_BINARY_DIR}/slice/${name}")
    set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
    file(MAKE_DIRECTORY "${artifacts}")
    set(dict)
    if(F_DICT)
      set(dict "-dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${F_DICT}")
    endif()
    # The scratch folder is emptied first so that every slice starts from the stored corpus
    # alone and takes the same time.
    add_test(NAME fuzz.${name}
      COMMAND bash -c "rm -rf \"$0\" && mkdir -p \"$0\" && exec \"$@\"" "${scratch}"
              $<TARGET_FILE:fuzz_${name}> -max_total_time=${F_SECONDS} -timeout=120
              -rss_limit_mb=3072 -max_len=${F_MAX_LEN} -print_final_stats=1 ${dict}
              "-artifact_prefix=${artifacts}/${name}-" "${scratch}" ${corpus})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  else()
    add_executable(fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${F_LIBS})
    add_test(NAME fuzz_replay.${name} COMMAND fuzz_replay_${name} ${corpus})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS cpu
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  endif()
endfunction()

isotrace_fuzz_target(scene_loader SECONDS 10 DICT scene.dict SEEDS scenes tests/scene/bad
  LIBS isotrace_common)
isotrace_fuzz_target(expression SECONDS 10 DICT expression.dict LIBS isotrace_expr)
isotrace_fuzz_target(derivative SECONDS 10 DICT expression.dict LIBS isotrace_expr)
isotrace_fuzz_target(image_metadata SECONDS 10 DICT metadata.dict LIBS isotrace_image)
set(emitter_libs isotrace_shader isotrace_common)
if(ISOTRACE_HAVE_CUDA)
  list(APPEND emitter_libs isotrace_cuda)
endif()
# Each input costs a glslang parse of two shaders and an NVRTC compile (about a second), so
# this slice is longer, its stored corpus small and its inputs short.
isotrace_fuzz_target(emitters SECONDS 60 DICT expression.dict MAX_LEN 512 LIBS ${emitter_libs})
