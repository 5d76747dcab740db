build/lib/params.o: lib/params.c lib/params.h lib/err.h lib/num.h
lib/params.h:
lib/err.h:
lib/num.h:
