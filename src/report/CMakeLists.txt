# Studies, the paper's claims and the HTML report; animation frames as WebP (libwebp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
target_sources(vbi PRIVATE study.c reference.c extra_figures.c claims.c anim.c figure_file.c html.c report.c sweep_report.c)
target_link_libraries(vbi PUBLIC PkgConfig::WEBP)
