# Builds the warehouse project in warehouse/ against hybrid installed with its tools
# component at PREFIX (-Wall -Wextra -Werror) and checks what a user gets:
# warehouse-plan's ALL counts agree across all strategies and with BFS, and
# warehouse-bench writes its tables. Prints the project's compile time.
#   cmake -DPREFIX=... -DSOURCE_DIR=<warehouse/> -DWORK_DIR=... -DGENERATOR=...
#         -DCXX_COMPILER=... -DJOBS=... -P warehouse.cmake
cmake_minimum_required(VERSION 3.20)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${status}): ${command}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
# No build type: unoptimised, assertions on. The test checks what the package gives a
# user, not its speed, and the project builds with -O0 in about half the CPU time of
# Release (measured: 100 CPU-s for the whole test against 171).
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE= -DCMAKE_PREFIX_PATH=${PREFIX})
string(TIMESTAMP start "%s")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build --parallel ${JOBS})
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "warehouse: built in ${seconds} s")
set(bin ${WORK_DIR}/build)

set(strategies pre int int-la filt repl repl-inc repl-batch)
file(GLOB instances ${SOURCE_DIR}/instances/*.json)
foreach(instance ${instances})
  run(${bin}/warehouse-bfs ${instance})
  string(REPLACE " " ";" counts "${run_output}")
  list(GET counts 0 expected)
  string(STRIP "${expected}" expected)
  list(GET counts 1 candidates)
  string(STRIP "${candidates}" candidates)
  if(expected EQUAL 0 OR expected EQUAL candidates)
    message(FATAL_ERROR "${instance}: ${expected} feasible plans of ${candidates}: the checks must cut some, not all")
  endif()
  set(runs 0)
  foreach(clear ${strategies})
    foreach(load ${strategies})
      # Two Replan modes at once are refused by the library; skip those pairs.
      if(clear MATCHES "^repl" AND load MATCHES "^repl" AND NOT clear STREQUAL load)
        continue()
      endif()
      run(${bin}/warehouse-plan --instance ${instance} --strategy clear=${clear},load=${load} --mode all --timeout 60)
      string(JSON plans GET "${run_output}" plans)
      if(NOT plans EQUAL expected)
        message(FATAL_ERROR "${instance} clear=${clear},load=${load}: ${plans} plans, BFS counts ${expected}")
      endif()
      math(EXPR runs "${runs} + 1")
    endforeach()
  endforeach()
  run(${bin}/warehouse-plan --instance ${instance} --strategy all=none --mode all --timeout 60)
  string(JSON plans GET "${run_output}" plans)
  if(NOT plans EQUAL candidates)
    message(FATAL_ERROR "${instance} all=none: ${plans} plans, BFS counts ${candidates} without checks")
  endif()
  message(STATUS "${instance}: ${runs} strategy combinations, each ${expected} plans as BFS (${candidates} without checks)")
endforeach()

# The same mistakes are refused as by hybrid-plan, naming the flag or the field.
execute_process(COMMAND ${bin}/warehouse-plan --instance ${SOURCE_DIR}/instances/wh-01.json --strategy arm=int --mode all
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT status EQUAL 1 OR NOT err MATCHES "the domain has no check 'arm'")
  message(FATAL_ERROR "warehouse-plan --strategy arm=int: exit ${status}, ${err}")
endif()
file(WRITE ${WORK_DIR}/typo.json "{\"width\": 3, \"height\": 3, \"robot\": [0, 0], \"parcels\": [], \"dock\": [5, 1]}")
execute_process(COMMAND ${bin}/warehouse-plan --instance ${WORK_DIR}/typo.json --strategy all=int --mode all
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT status EQUAL 1 OR NOT err MATCHES "typo.json: dock.x: expected an integer in \\[0, 2\\], got 5")
  message(FATAL_ERROR "warehouse-plan on a bad dock: exit ${status}, ${err}")
endif()
run(${bin}/warehouse-plan --version)
if(NOT run_output MATCHES "^warehouse-plan [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "warehouse-plan --version: ${run_output}")
endif()

run(${bin}/warehouse-bench --instances ${SOURCE_DIR}/instances --timeout 30 --out ${WORK_DIR}/bench)
file(READ ${WORK_DIR}/bench/tables.md tables)
foreach(word "## warehouse" "| FILT |" "| INT |" "| PRE+INT |" "### Per instance (warehouse)" "wh-01")
  string(FIND "${tables}" "${word}" at)
  if(at LESS 0)
    message(FATAL_ERROR "warehouse-bench: tables.md lacks '${word}'")
  endif()
endforeach()
message(STATUS "warehouse-bench: tables.md written")
