# Compiles one snippet (-fsyntax-only). A must-pass file must compile; a
# must-fail file (one whose first line is "// expect: SENTENCE") must fail
# and its diagnostics must contain SENTENCE.
# Variables: COMPILER, SOURCE, INCLUDES (a ;-list of directories).
file(READ ${SOURCE} text)
set(flags -std=c++20 -fsyntax-only)
foreach(dir ${INCLUDES})
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${COMPILER} ${flags} ${SOURCE}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(text MATCHES "^// expect: ([^\n]*)\n")
  set(sentence "${CMAKE_MATCH_1}")
  if(status EQUAL 0)
    message(FATAL_ERROR "${SOURCE} compiled, but it must fail with: ${sentence}")
  endif()
  string(FIND "${out}" "${sentence}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${SOURCE} failed without the sentence '${sentence}':\n${out}")
  endif()
elseif(NOT status EQUAL 0)
  message(FATAL_ERROR "${SOURCE} must compile:\n${out}")
endif()
