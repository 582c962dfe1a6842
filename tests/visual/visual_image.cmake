# One visual test, run by CTest as
#   cmake -DVBI=<vbi> -DNAME=<name> -DPRODUCES=<relpath> -DARGS=<a|b|...>
#         -DBASELINES=<dir> -DACTUAL=<dir> -DOUT=<dir> -DTOLERANCE=<options> -P visual_image.cmake
# from the source directory: runs `vbi ARGS -o OUT/run`, takes OUT/run/PRODUCES
# as NAME.png (also copied to ACTUAL for `vbi regress --update`), and compares
# it with baselines/NAME.png and its alternates NAME_<n>.png by `vbi regress`.
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" TOLERANCE "${TOLERANCE}")
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/baseline ${OUT}/actual ${ACTUAL})

execute_process(COMMAND ${VBI} ${args} -o ${OUT}/run RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/run/${PRODUCES})
  message(FATAL_ERROR "vbi ${args} -o ${OUT}/run failed (${rc}) or wrote no ${PRODUCES}: ${out}${err}")
endif()
file(COPY_FILE ${OUT}/run/${PRODUCES} ${OUT}/actual/${NAME}.png)
file(COPY_FILE ${OUT}/run/${PRODUCES} ${ACTUAL}/${NAME}.png)

# this image's baselines only, so the others do not count as missing here
file(GLOB baselines ${BASELINES}/${NAME}.png ${BASELINES}/${NAME}_[0-9]*.png)
foreach(b ${baselines})
  file(COPY ${b} DESTINATION ${OUT}/baseline)
endforeach()

execute_process(COMMAND ${VBI} regress ${OUT}/baseline ${OUT}/actual -o ${OUT}/report ${TOLERANCE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  if(NOT baselines)
    set(hint "no baseline yet: check the image, then run\n  ${VBI} regress ${BASELINES} ${ACTUAL} -o ${OUT}/update --update\n")
  endif()
  message(FATAL_ERROR "${NAME}.png differs from its baseline (exit ${rc}).\n${hint}"
                      "Diff report: ${OUT}/report/index.html")
endif()
