# src/regress's library functions, called directly on folders of small PNGs.
add_executable(regress_test_library test_regress.c ${CMAKE_CURRENT_SOURCE_DIR}/../test_util.c)
target_include_directories(regress_test_library PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(regress_test_library PRIVATE vbi)
add_test(NAME regress_library COMMAND regress_test_library ${CMAKE_CURRENT_BINARY_DIR})
