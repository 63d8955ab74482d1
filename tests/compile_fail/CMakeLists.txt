# Compile-fail tests in pairs: each <case>_fail.cpp names the sentence its
# diagnostics must contain; its twin <case>_pass.cpp differs only in the
# mistake and must compile.
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(includes ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR} ${eigen_include})
foreach(case two_policies unknown_check unlisted_fluent fluent_arity missing_checks replan_modes
             no_reads no_initial no_goal per_object_reads check_as_policy)
  foreach(kind fail pass)
    add_test(NAME compile_fail_${case}_${kind}
             COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
                     -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/${case}_${kind}.cpp
                     "-DINCLUDES=${includes}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/compile.cmake)
  endforeach()
endforeach()
