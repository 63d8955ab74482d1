# The fuzz targets replayed without libFuzzer: every seed (the shipped instances and
# CNF corpus, and seeds/) and
# every past finding (regressions/<target>/) runs through its target in the normal
# build. The fuzzing itself is run.sh (clang, libFuzzer); .ci/run runs it briefly.
add_executable(fuzz_replay_dimacs replay.cpp dimacs.cpp)
add_executable(fuzz_replay_legged_instance replay.cpp legged_instance.cpp)
add_executable(fuzz_replay_manipulation_instance replay.cpp manipulation_instance.cpp)

set(seeds_dimacs ${HYBRID_REFERENCE_DIR}/cnf ${CMAKE_CURRENT_SOURCE_DIR}/seeds/dimacs)
set(seeds_instance ${HYBRID_EXAMPLES_DIR}/legged/instances ${HYBRID_EXAMPLES_DIR}/manipulation/instances
  ${HYBRID_REFERENCE_DIR}/tiny ${CMAKE_CURRENT_SOURCE_DIR}/seeds/instances)
foreach(target dimacs legged_instance manipulation_instance)
  set(exe fuzz_replay_${target})
  target_link_libraries(${exe} PRIVATE hybrid_dev nlohmann_json::nlohmann_json)
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  set(inputs ${seeds_instance})
  if(target STREQUAL dimacs)
    set(inputs ${seeds_dimacs})
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  add_test(NAME ${exe} COMMAND ${exe} ${inputs})
endforeach()
hybrid_compiled_engines(fuzz_replay_legged_instance legged)
hybrid_compiled_engines(fuzz_replay_manipulation_instance manipulation)
