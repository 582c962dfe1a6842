# Ids are unique across a report's studies and sweeps, studies first:
# "x y.ini" and "x_y.ini" both reduce to x_y, so the second is numbered x_y_2,
# and a sweep case named x_y_2 then becomes x_y_2_2. Run as
#   cmake -DVBI=<vbi> -DOUT=<dir> -P unique_ids.cmake
file(REMOVE_RECURSE ${OUT})
set(small "[figure]\nwidth = 400\nheight = 300\n")
file(WRITE "${OUT}/in/x y.ini" "${small}")
file(WRITE "${OUT}/in/x_y.ini" "${small}")
file(WRITE "${OUT}/in/x_y_2.ini" "[sweep]\nmotion.v0 = 20, 30\noutputs = w_mid_max\n${small}")
execute_process(COMMAND ${VBI} report ${OUT}/in -o ${OUT}/out --quiet RESULT_VARIABLE rc ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vbi report failed (${rc}): ${stderr}")
endif()
file(READ ${OUT}/out/report.html html)
string(REGEX MATCHALL "id=\"(study|sweep)-[^\"]*\"" ids "${html}")
set(want "id=\"study-x_y\"" "id=\"study-x_y_2\"" "id=\"sweep-x_y_2_2\"")
if(NOT ids STREQUAL want)
  message(FATAL_ERROR "section ids ${ids}, want ${want}")
endif()
