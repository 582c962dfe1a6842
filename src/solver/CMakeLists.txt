target_sources(vbi PRIVATE integrate.c sampling.c fast_vector.c)
