build/lib/model.o: lib/model.c lib/model.h lib/err.h lib/params.h
lib/model.h:
lib/err.h:
lib/params.h:
