# Writes the self-containment units of the headers under ROOT/PREFIX: one file per
# header, OUT/<header>.cpp (with .hpp replaced), of which some are empty.
#   cmake -DROOT=<include root> -DPREFIX=hybrid -DOUT=<folder> -P self_contained.cmake
#
# A unit that includes x1, x2, ..., xn in that order, where each header includes the one
# before it (directly or not) and not the one after it, checks that each of them compiles
# on its own: x1 comes first in the unit, and each later x_i sees only what its own
# includes bring, since everything before it is in its include closure anyway. So the
# headers are covered by such chains (greedily, from the header with the largest closure
# down), and each chain is one unit: the include closure of its last header is parsed
# once for all of them (the library's headers, built with two jobs on a 2-core machine:
# 116 CPU-s one unit per header, 69 as chains). A header whose include closure holds it back (solver.hpp and the files of its
# member definitions include each other) starts a chain of its own. Each unit then
# includes its headers again, which checks their include guards.
cmake_minimum_required(VERSION 3.20)

file(GLOB_RECURSE headers RELATIVE ${ROOT} ${ROOT}/${PREFIX}/*.hpp)
list(SORT headers)

# The direct includes of each header among `headers`: "x.hpp" relative to the header's
# folder or to ROOT, <x.hpp> relative to ROOT.
foreach(h ${headers})
  get_filename_component(dir ${h} DIRECTORY)
  file(STRINGS ${ROOT}/${h} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  set(direct)
  foreach(line ${lines})
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*$" "\\1" path "${line}")
    foreach(candidate ${ROOT}/${dir}/${path} ${ROOT}/${path})
      get_filename_component(candidate ${candidate} ABSOLUTE)
      file(RELATIVE_PATH candidate ${ROOT} ${candidate})
      if(candidate IN_LIST headers)
        list(APPEND direct ${candidate})
        break()
      endif()
    endforeach()
  endforeach()
  set(direct_${h} ${direct})
endforeach()

# Include closures (without the header itself, unless a cycle brings it back).
foreach(h ${headers})
  set(closure)
  set(todo ${direct_${h}})
  while(todo)
    list(POP_BACK todo x)
    if(NOT x IN_LIST closure)
      list(APPEND closure ${x})
      list(APPEND todo ${direct_${x}})
    endif()
  endwhile()
  list(REMOVE_ITEM closure ${h})
  set(closure_${h} ${closure})
  list(LENGTH closure size_${h})
endforeach()

# Largest closure first (ties by name, for a stable result).
set(by_size)
foreach(h ${headers})
  math(EXPR key "100000 - ${size_${h}}")
  list(APPEND by_size "${key}|${h}")
endforeach()
list(SORT by_size)

set(covered)
set(tops)
foreach(entry ${by_size})
  string(REGEX REPLACE "^[0-9]+\\|" "" h "${entry}")
  if(h IN_LIST covered)
    continue()
  endif()
  set(chain ${h})
  list(APPEND covered ${h})
  set(current ${h})
  while(TRUE)
    # The next header down: in the current one's closure, not including it back, not
    # yet covered; the one with the largest closure, so that chains run long.
    set(next)
    set(next_size -1)
    foreach(x ${closure_${current}})
      if(NOT x IN_LIST covered AND NOT current IN_LIST closure_${x} AND size_${x} GREATER next_size)
        set(next ${x})
        set(next_size ${size_${x}})
      endif()
    endforeach()
    if(NOT next)
      break()
    endif()
    list(PREPEND chain ${next})
    list(APPEND covered ${next})
    set(current ${next})
  endwhile()
  list(APPEND tops ${h})
  set(chain_${h} ${chain})
endforeach()

foreach(h ${headers})
  string(REGEX REPLACE "\\.hpp$" ".cpp" unit ${OUT}/${h})
  if(h IN_LIST tops)
    set(content "// Self-containment of ${h} and the headers it includes before it (self_contained.cmake).\n")
    foreach(x ${chain_${h}} ${chain_${h}})
      string(APPEND content "#include <${x}>\n")
    endforeach()
  else()
    set(content "// ${h}: checked in the unit of a header that includes it (self_contained.cmake).\n")
  endif()
  # Written every time: the units leave no object (-fsyntax-only), so each build of the
  # test compiles them all again anyway.
  file(WRITE ${unit} "${content}")
endforeach()
