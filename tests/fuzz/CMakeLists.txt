# Fuzz targets: the case-file reader (fuzz_case.cpp) and the mesh loader (fuzz_mesh.cpp).
# With LEAP_FUZZ (clang, ./make.sh fuzz) they link libFuzzer; in every build, replay.cpp runs the
# same targets over the regression inputs (every input that ever failed) and the seeds, in ctest.
# Seeds: the case files of validation/ and tests/data/; the small meshes of seeds/mesh/ (first byte:
# the file type, fuzz_mesh.cpp).
file(GLOB LEAP_CASE_SEEDS ${PROJECT_SOURCE_DIR}/validation/*/case.toml ${PROJECT_SOURCE_DIR}/tests/data/*/case.toml)
set(LEAP_FUZZ_SEEDS_case ${LEAP_CASE_SEEDS})
set(LEAP_FUZZ_SEEDS_mesh ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh)
foreach(target case mesh)
  add_executable(fuzz_${target}_replay fuzz_${target}.cpp replay.cpp)
  if(target STREQUAL "case")
    target_link_libraries(fuzz_${target}_replay PRIVATE leap_case)
  else()
    target_link_libraries(fuzz_${target}_replay PRIVATE leap_body)
  endif()
  add_test(NAME fuzz.${target}_regressions
    COMMAND fuzz_${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target} ${LEAP_FUZZ_SEEDS_${target}})
  set_tests_properties(fuzz.${target}_regressions PROPERTIES LABELS fuzz TIMEOUT 120)
  if(LEAP_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE $<IF:$<STREQUAL:${target},case>,leap_case,leap_body>)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${target} PRIVATE LEAP_LIBFUZZER)
  endif()
endforeach()
