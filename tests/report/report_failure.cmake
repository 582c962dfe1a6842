# Shared by the report test scripts: `vbi report INPUT -o OUT` must exit 1
# with a message holding every string of ARGN (left in REPORT_STDERR).
# Needs VBI set.
function(report_must_fail input out)
  execute_process(COMMAND ${VBI} report ${input} -o ${out}
                  RESULT_VARIABLE rc ERROR_VARIABLE stderr OUTPUT_VARIABLE stdout)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "${input}: exit ${rc}, want 1 (${stderr})")
  endif()
  foreach(s ${ARGN})
    string(FIND "${stderr}" "${s}" at)
    if(at LESS 0)
      message(FATAL_ERROR "${input}: the message does not name '${s}': ${stderr}")
    endif()
  endforeach()
  set(REPORT_STDERR "${stderr}" PARENT_SCOPE)
endfunction()
