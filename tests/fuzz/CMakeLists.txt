# libFuzzer harnesses (VBI_FUZZ=ON, clang): one per input format vbi reads.
# tests/fuzz/run.sh runs them (a short smoke in .ci/run, longer by hand).
set(VBI_FUZZERS fuzz_case fuzz_road fuzz_reference fuzz_png fuzz_sweep fuzz_merge)
foreach(f ${VBI_FUZZERS})
  add_executable(${f} ${f}.c)
  target_include_directories(${f} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${f} PRIVATE vbi)
  target_link_options(${f} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzzers DEPENDS ${VBI_FUZZERS})
