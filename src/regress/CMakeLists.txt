# Visual regression testing: perceptual image comparison (src/image, pure
# pixels) and directory runs with HTML and JUnit reports. The PNG reader
# itself comes with src/render (png_io.c).
target_sources(vbi PRIVATE
  regress.c regress_files.c regress_page.c regress_plot.c regress_html.c junit.c
  ${CMAKE_SOURCE_DIR}/src/image/imgdiff.c)
