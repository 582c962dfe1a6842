# Pure pixels, no GL: PNG reading and writing, and the perceptual comparison
# that vbi imgdiff and vbi regress use.
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
target_sources(vbi PRIVATE png_io.c imgdiff.c)
target_link_libraries(vbi PUBLIC PNG::PNG ZLIB::ZLIB)
