build/lib/integ.o: lib/integ.c lib/integ.h lib/err.h
lib/integ.h:
lib/err.h:
