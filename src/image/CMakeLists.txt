# Pure pixels, no GL. The sources are added to the vbi library from
# src/render/CMakeLists.txt (the top level need not know this directory).
target_sources(vbi PRIVATE png_io.c)
