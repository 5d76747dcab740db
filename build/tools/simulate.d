build/tools/simulate.o: tools/simulate.c lib/num.h lib/setup.h \
 lib/model.h lib/err.h lib/params.h lib/stream.h lib/sim.h lib/integ.h \
 lib/stream.h
lib/num.h:
lib/setup.h:
lib/model.h:
lib/err.h:
lib/params.h:
lib/stream.h:
lib/sim.h:
lib/integ.h:
lib/stream.h:
