target_sources(vbi PRIVATE status.c atomic_file.c clock.c decimal.c file_tree.c number_text.c pool.c)
