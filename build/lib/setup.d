build/lib/setup.o: lib/setup.c lib/setup.h lib/model.h lib/err.h \
 lib/params.h lib/stream.h
lib/setup.h:
lib/model.h:
lib/err.h:
lib/params.h:
lib/stream.h:
