# What the visual tests' tolerance catches and what it lets pass, run by CTest as
#   cmake -DVBI=<vbi> -DPERTURB=<visual_perturb> -DBASELINES=<dir> -DOUT=<dir>
#         -DTOLERANCE=<imgdiff options> -DFRAME_SIZE=<--set options> -DMODE=<mode> -P visual_tolerance.cmake
# from the source directory. Every mode starts from the mid_span baseline
# (cases/paper.ini at t = 2.5 s, 640x360): the pixel boxes below are places
# in that picture (the vehicle in the main view, the inset plot's title).
cmake_minimum_required(VERSION 3.22) # IN_LIST
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(BASE ${BASELINES}/mid_span.png)
set(VEHICLE_BOX 288 76 48 27)   # x y w h: body, springs and wheels above the deck
set(TITLE_BOX 321 159 80 12)    # "Mid-span deflection"
string(REPLACE "|" ";" FRAME_SIZE "${FRAME_SIZE}")
string(REPLACE "|" ";" TOLERANCE "${TOLERANCE}")

function(perturb)
  execute_process(COMMAND ${PERTURB} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "perturb ${ARGN}: ${err}")
  endif()
endfunction()

function(render out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${RENDER_ENV}
                          ${VBI} render cases/paper.ini -o ${out} --quiet --at 2.5 ${FRAME_SIZE} ${ARGN}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "vbi render ${ARGN} failed (${rc}): ${err}")
  endif()
endfunction()

# Compares the baseline with `image` under the tolerance; `want` is imgdiff's
# exit status: 1 (must be caught) or 0 (must pass).
function(expect want image what)
  get_filename_component(stem ${image} NAME_WE)
  execute_process(COMMAND ${VBI} imgdiff ${BASE} ${image} ${TOLERANCE} --diff ${OUT}/${stem}_diff.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${what}: ${out}${err}")
  if(NOT rc EQUAL want)
    if(want EQUAL 1)
      set(verdict "was not caught")
    else()
      set(verdict "was not let pass")
    endif()
    message(FATAL_ERROR "${what} ${verdict} by ${TOLERANCE} (exit ${rc}):\n${out}${err}"
                        "diff image: ${OUT}/${stem}_diff.png")
  endif()
endfunction()

if(MODE STREQUAL "declared")
  # every baseline is NAME.png or NAME_<n>.png of a declared image
  string(REPLACE "|" ";" names "${NAMES}")
  file(GLOB files RELATIVE ${BASELINES} ${BASELINES}/*.png)
  foreach(f ${files})
    string(REGEX REPLACE "\\.png$" "" stem "${f}")
    string(REGEX REPLACE "_[0-9]+$" "" primary "${stem}")
    if(NOT stem IN_LIST names AND NOT primary IN_LIST names)
      message(FATAL_ERROR "tests/visual/baselines/${f} belongs to no vbi_visual_* line in tests/visual/CMakeLists.txt")
    endif()
  endforeach()
  list(LENGTH files n)
  message(STATUS "${n} baselines, all declared")

elseif(MODE STREQUAL "shift_rerender")
  # front_start moved by one pixel's worth of metres: the main view draws
  # 0.86 * width px across the span, so 1 px = span / (0.86 * 640) m
  math(EXPR um "100 * 100000000 / (86 * 640)")   # micrometres, span 100 m
  math(EXPR whole "${um} / 1000000")
  math(EXPR frac "${um} % 1000000 + 1000000")
  string(SUBSTRING "${frac}" 1 6 frac)
  set(shift "${whole}.${frac}")
  render(${OUT}/shifted --set motion.front_start=${shift})
  expect(1 ${OUT}/shifted/still.png "front_start = ${shift} m (1 px)")
  # the same with the header and the lower panels blanked in both pictures:
  # the shift in the main view alone is caught, not only the changed numbers
  perturb(blank ${BASE} ${OUT}/base_masked.png 0 0 640 38 ffffff)
  perturb(blank ${OUT}/base_masked.png ${OUT}/base_masked.png 0 150 640 210 ffffff)
  perturb(blank ${OUT}/shifted/still.png ${OUT}/shifted_masked.png 0 0 640 38 ffffff)
  perturb(blank ${OUT}/shifted_masked.png ${OUT}/shifted_masked.png 0 150 640 210 ffffff)
  set(BASE ${OUT}/base_masked.png)
  expect(1 ${OUT}/shifted_masked.png "1 px shift, main view only")

elseif(MODE STREQUAL "shift_vehicle")
  # the vehicle alone moved one pixel right in the picture
  perturb(shift ${BASE} ${OUT}/shift_vehicle.png ${VEHICLE_BOX} 1)
  expect(1 ${OUT}/shift_vehicle.png "vehicle shifted by 1 px")

elseif(MODE STREQUAL "recolour")
  # the vehicle's light blue body (e2e9f2) turned beige-grey (f2e9da): a
  # change pixelmatch's default threshold 0.1 would let pass
  perturb(recolour ${BASE} ${OUT}/recolour.png ${VEHICLE_BOX} 16 0 -24)
  expect(1 ${OUT}/recolour.png "vehicle recoloured by (+16, 0, -24)")

elseif(MODE STREQUAL "missing_label")
  perturb(blank ${BASE} ${OUT}/missing_label.png ${TITLE_BOX} ffffff)
  expect(1 ${OUT}/missing_label.png "plot title blanked out")

elseif(MODE STREQUAL "edge_noise")
  # +-1..2 levels (and, for margin, +-1..6) on every edge pixel, as CPUs differ
  foreach(amp 1 2 6)
    foreach(seed 1 2 3)
      perturb(noise ${BASE} ${OUT}/noise_${amp}_${seed}.png ${amp} ${seed})
      expect(0 ${OUT}/noise_${amp}_${seed}.png "edge noise +-${amp}, seed ${seed}")
    endforeach()
  endforeach()

elseif(MODE STREQUAL "cpu_caps")
  # llvmpipe's JIT with other CPU feature sets draws edges a level apart
  foreach(caps nosse sse4.1 avx)
    set(RENDER_ENV GALLIUM_OVERRIDE_CPU_CAPS=${caps})
    render(${OUT}/${caps})
    # the raw difference, to show what the tolerance absorbs
    execute_process(COMMAND ${VBI} imgdiff ${BASE} ${OUT}/${caps}/still.png --threshold 0 --count-aa
                    OUTPUT_VARIABLE raw ERROR_VARIABLE raw)
    message(STATUS "exact comparison: ${raw}")
    expect(0 ${OUT}/${caps}/still.png "llvmpipe with CPU caps ${caps}")
  endforeach()

else()
  message(FATAL_ERROR "unknown MODE ${MODE}")
endif()
