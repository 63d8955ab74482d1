# Builds the consumer project from scratch and runs it (cmake -P, driven by ctest).
#   MODE=find_package      find_package(hybrid CONFIG REQUIRED) with CMAKE_PREFIX_PATH at
#                          PREFIX, where install.cmake installed this project
#   MODE=add_subdirectory  add_subdirectory(<hybrid source dir>) from the consumer
# Also: HYBRID_SOURCE_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, GENERATOR, CXX_COMPILER, JOBS.
cmake_minimum_required(VERSION 3.20)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${status}): ${command}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(consumer_options -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)
if(MODE STREQUAL "find_package")
  list(APPEND consumer_options -DCMAKE_PREFIX_PATH=${PREFIX})
elseif(MODE STREQUAL "add_subdirectory")
  list(APPEND consumer_options -DHYBRID_SOURCE_DIR=${HYBRID_SOURCE_DIR})
else()
  message(FATAL_ERROR "MODE must be find_package or add_subdirectory, not '${MODE}'")
endif()

run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DHYBRID_CONSUMER_MODE=${MODE} ${consumer_options})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build --parallel ${JOBS})

# run_program(NAME): runs the consumer's program NAME, which must exit with 0.
function(run_program name)
  execute_process(COMMAND ${WORK_DIR}/build/${name}
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  message(STATUS "${name}: ${output}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name} exited with ${status}")
  endif()
endfunction()

run_program(hybrid_consumer)
if(MODE STREQUAL "add_subdirectory") # built only there (consumer/CMakeLists.txt)
  run_program(hybrid_consumer_warnings)
endif()
