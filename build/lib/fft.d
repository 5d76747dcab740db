build/lib/fft.o: lib/fft.c lib/fft.h lib/err.h
lib/fft.h:
lib/err.h:
