build/lib/stream.o: lib/stream.c lib/stream.h lib/err.h lib/num.h
lib/stream.h:
lib/err.h:
lib/num.h:
