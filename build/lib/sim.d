build/lib/sim.o: lib/sim.c lib/sim.h lib/integ.h lib/err.h lib/model.h \
 lib/params.h
lib/sim.h:
lib/integ.h:
lib/err.h:
lib/model.h:
lib/params.h:
