# Sweeps in the report: a sweep folder, a folder of sweep cases and sweep
# folders, and bad sweep folders. Run as
#   cmake -DVBI=<vbi> -DCHECK=<check_report> -DCHECK_SWEEP=<check_sweep> -DSRC=<tests/report>
#         -DOUT=<dir> -P sweep_report.cmake
file(REMOVE_RECURSE ${OUT})

function(run_ok)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}: ${out}${err}")
  endif()
  message(STATUS "${out}${err}")
endfunction()

# a 3 x 3 sweep with two failed runs, reported from its output folder
run_ok(${VBI} sweep ${SRC}/sweeps/tiny.ini -o ${OUT}/tiny --quiet)
run_ok(${VBI} report ${OUT}/tiny -o ${OUT}/r --quiet)
run_ok(${CHECK} ${OUT}/r/report.html 2)
run_ok(${CHECK_SWEEP} ${OUT}/r tiny ${OUT}/tiny/summary.json)
# the same report again, into the same folder: the same bytes
file(COPY_FILE ${OUT}/r/report.html ${OUT}/first.html)
run_ok(${VBI} report ${OUT}/tiny -o ${OUT}/r --quiet)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/first.html ${OUT}/r/report.html RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "two reports of the same sweep differ")
endif()
file(READ ${OUT}/r/report.html html)
foreach(s "id=\"sweeps\"" "class=\"worst-runs\"" "data/tiny-sweep.csv" "<code>motion.v0</code>" "9 runs, 2 failed")
  string(FIND "${html}" "${s}" at)
  if(at LESS 0)
    message(FATAL_ERROR "report.html lacks '${s}'")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/tiny/sweep.csv ${OUT}/r/data/tiny-sweep.csv
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "data/tiny-sweep.csv is not the sweep's sweep.csv")
endif()

# a folder: the sweep folder, sweep cases of two keys, one key and three keys
# (the report runs those itself): 2 + 2 + 1 + 2 figures
file(MAKE_DIRECTORY ${OUT}/mixed)
file(COPY ${OUT}/tiny DESTINATION ${OUT}/mixed)
file(COPY ${SRC}/sweeps/one_key.ini ${SRC}/sweeps/three_keys.ini ${SRC}/../sweep/small.ini DESTINATION ${OUT}/mixed)
run_ok(${VBI} report ${OUT}/mixed -o ${OUT}/m --quiet)
run_ok(${CHECK} ${OUT}/m/report.html 7)
file(READ ${OUT}/m/report.html html)
string(FIND "${html}" "1 more swept key: the figures show, for each (v0, a), the largest DAF over it" at)
if(at LESS 0)
  message(FATAL_ERROR "the three-key sweep does not say its map folds the third key")
endif()
foreach(f figures/tiny-daf-map.png figures/small-daf-map.png figures/small-daf-speed.png
          figures/one_key-daf-speed.png data/one_key-sweep.csv)
  if(NOT EXISTS ${OUT}/m/${f})
    message(FATAL_ERROR "${f} is missing from the folder's report")
  endif()
endforeach()
if(EXISTS ${OUT}/m/figures/one_key-daf-map.png OR EXISTS ${OUT}/m/sweeps OR EXISTS ${OUT}/m/.vbi-report.partial)
  message(FATAL_ERROR "the folder's report has a map of one key or leftovers of its sweeps")
endif()

# a folder of a case file and a `vbi run` output folder (summary.json without sweep_hash):
# the run folder is no sweep, the report is the case's
file(MAKE_DIRECTORY ${OUT}/with_run)
file(WRITE ${OUT}/with_run/fast.ini "[motion]\nv0 = 30\n")
run_ok(${VBI} run ${OUT}/with_run/fast.ini -o ${OUT}/with_run/fast_out --quiet)
if(NOT EXISTS ${OUT}/with_run/fast_out/summary.json)
  message(FATAL_ERROR "vbi run wrote no summary.json")
endif()
run_ok(${VBI} report ${OUT}/with_run -o ${OUT}/wr --quiet)
file(READ ${OUT}/wr/report.html html)
string(FIND "${html}" "id=\"sweeps\"" at)
if(NOT at LESS 0)
  message(FATAL_ERROR "the vbi run folder was reported as a sweep")
endif()

# bad sweep folders: exit 1, a clear message, no report left
include(${CMAKE_CURRENT_LIST_DIR}/report_failure.cmake)
function(expect_failure input out)  # ARGN: strings the message must hold
  report_must_fail(${input} ${out} ${ARGN})
  if(EXISTS ${out})
    message(FATAL_ERROR "${input}: ${out} was created and left behind")
  endif()
  message(STATUS "${input}: ${REPORT_STDERR}")
endfunction()

file(MAKE_DIRECTORY ${OUT}/bad/missing)
file(COPY_FILE ${OUT}/tiny/summary.json ${OUT}/bad/missing/summary.json)
expect_failure(${OUT}/bad/missing ${OUT}/x1 "missing" "no sweep.csv")
file(MAKE_DIRECTORY ${OUT}/bad/truncated)
file(READ ${OUT}/tiny/sweep.csv csv)
string(SUBSTRING "${csv}" 0 300 cut)
file(WRITE ${OUT}/bad/truncated/sweep.csv "${cut}")
expect_failure(${OUT}/bad/truncated ${OUT}/x2 "truncated/sweep.csv" "line" "fields")
file(MAKE_DIRECTORY ${OUT}/bad/header)
file(WRITE ${OUT}/bad/header/sweep.csv "run,motion.v0,w_mid_max,status\n0,10,0.01,ok\n")
expect_failure(${OUT}/bad/header ${OUT}/x3 "header/sweep.csv" "daf")
file(MAKE_DIRECTORY ${OUT}/bad/text)
file(WRITE ${OUT}/bad/text/sweep.csv "run,motion.v0,daf,status\n0,fast,1.1,ok\n")
expect_failure(${OUT}/bad/text ${OUT}/x4 "text/sweep.csv" "line 2" "fast")
# one bad sweep in a folder: nothing of the good one is written either
file(MAKE_DIRECTORY ${OUT}/bad/folder)
file(COPY ${OUT}/tiny ${OUT}/bad/truncated DESTINATION ${OUT}/bad/folder)
expect_failure(${OUT}/bad/folder ${OUT}/x5 "truncated/sweep.csv")
# distinct values in every row: 50 x 50 cells for 50 rows is no grid, refused before allocating
file(MAKE_DIRECTORY ${OUT}/bad/scatter)
set(csv "run,motion.v0,motion.a,daf,status\n")
foreach(i RANGE 0 49)
  math(EXPR v "10 + ${i}")
  math(EXPR a "${i} - 25")
  string(APPEND csv "${i},${v},${a}.5,1.1,ok\n")
endforeach()
file(WRITE ${OUT}/bad/scatter/sweep.csv "${csv}")
expect_failure(${OUT}/bad/scatter ${OUT}/x6 "scatter/sweep.csv"
               "sweep.csv is not a grid over motion.v0 and motion.a: 50 x 50 cells for 50 rows")

# Runs that stop before the static peak position have no DAF: their cells are
# masked (grey) and counted though no run failed; the maximum's place is named.
run_ok(${VBI} report ${SRC}/sweeps/braking.ini -o ${OUT}/braking --quiet)
file(READ ${OUT}/braking/report.html html)
foreach(s "data-sweep-failed=\"0\"" "<span data-masked=\"2\">2 grey cells without a DAF: their runs stop before"
          "The largest DAF lies on the grid's edge, at the largest v0 and the largest a")
  string(FIND "${html}" "${s}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the braking sweep's report lacks ${s}")
  endif()
endforeach()
