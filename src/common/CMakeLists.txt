target_sources(vbi PRIVATE status.c atomic_file.c clock.c decimal.c number_text.c)
