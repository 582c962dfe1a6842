# Bad studies fail with exit 1, a message naming the file, key and value,
# and leave no report behind. Run as
#   cmake -DVBI=<vbi> -DSRC=<tests/report> -DOUT=<dir> -P errors.cmake
file(REMOVE_RECURSE ${OUT})

include(${CMAKE_CURRENT_LIST_DIR}/report_failure.cmake)
function(expect_failure input out)  # ARGN: strings the message must hold
  report_must_fail(${input} ${out} ${ARGN})
  if(EXISTS ${out}/report.html OR EXISTS ${out}/figures OR EXISTS ${out}/data OR EXISTS ${out}/.vbi-report.partial)
    message(FATAL_ERROR "${input}: a report was left in ${out}")
  endif()
  if(EXISTS ${out})
    message(FATAL_ERROR "${input}: ${out} was created and left behind")
  endif()
  message(STATUS "${input}: ${REPORT_STDERR}")
endfunction()

expect_failure(${SRC}/bad/unknown_key.ini ${OUT}/a "unknown_key.ini" "study.vary" "motion.speed")
expect_failure(${SRC}/bad/empty_values.ini ${OUT}/b "empty_values.ini" "study.values" "empty")
expect_failure(${SRC}/bad/bad_value.ini ${OUT}/c "bad_value.ini" "motion.a" "fast")
expect_failure(${SRC}/bad/range_value.ini ${OUT}/d "range_value.ini" "motion.v0" "-5")
expect_failure(${SRC}/bad/empty_item.ini ${OUT}/e "empty_item.ini" "value 2" "empty")
expect_failure(${SRC}/bad/values_without_vary.ini ${OUT}/f "values_without_vary.ini" "study.vary")
# one bad case in a folder: nothing of the good one is written either
expect_failure(${SRC}/bad_folder ${OUT}/g "b_bad.ini" "motion.a" "x9")
# a folder's report.ini with a mistyped key: named with its line and the keys it takes
expect_failure(${SRC}/bad_report_ini ${OUT}/j "bad_report_ini/report.ini:3" "report.citaton" "report.title and report.citation")
# a bad report.reference file: its line 7 holds a word for a number
expect_failure(${SRC}/reference/bad_reference.ini ${OUT}/i "reference/bad_reference.csv:7: field 3 (theirs) 'three' is not a number")
# an existing output folder keeps what it had and gets nothing new
file(MAKE_DIRECTORY ${OUT}/h)
file(WRITE ${OUT}/h/keep.txt "mine")
execute_process(COMMAND ${VBI} report ${SRC}/bad/bad_value.ini -o ${OUT}/h RESULT_VARIABLE rc ERROR_QUIET OUTPUT_QUIET)
file(GLOB left RELATIVE ${OUT}/h ${OUT}/h/* ${OUT}/h/.*)
if(NOT rc EQUAL 1 OR NOT left STREQUAL "keep.txt")
  message(FATAL_ERROR "existing folder: exit ${rc}, left ${left}")
endif()
