target_sources(vbi PRIVATE case_file.c validate.c)
