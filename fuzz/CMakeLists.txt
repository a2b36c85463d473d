# libFuzzer targets, one per parser of untrusted input (docs/hardening.md). Built only with
# -DREPLAN_FUZZ=ON and clang; scripts/fuzz.sh builds and runs them.
add_library(replan_fuzz_common STATIC fuzz_common.cc)
target_link_libraries(replan_fuzz_common PUBLIC replan_sim)

set(REPLAN_FUZZ_TARGETS reward_program predicate task catalogue structured records)
set(reward_program_LIBS replan_control)
set(predicate_LIBS replan_bench)
set(task_LIBS replan_bench)
set(catalogue_LIBS replan_control)
set(structured_LIBS replan_llm)
set(records_LIBS replan_harness)

foreach(target ${REPLAN_FUZZ_TARGETS})
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_compile_options(${target}_fuzz PRIVATE ${REPLAN_WARNINGS})
  target_link_libraries(${target}_fuzz PRIVATE replan_fuzz_common ${${target}_LIBS})
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_targets)
foreach(target ${REPLAN_FUZZ_TARGETS})
  add_dependencies(fuzz_targets ${target}_fuzz)
endforeach()
