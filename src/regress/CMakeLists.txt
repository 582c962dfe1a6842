# Visual regression testing: directory runs with HTML and JUnit reports over
# src/image's perceptual comparison.
target_sources(vbi PRIVATE
  regress.c regress_files.c regress_page.c regress_plot.c regress_html.c junit.c)
