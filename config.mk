# config.mk: compiler, flags and libraries.  Override on the command line,
# e.g. make CC=clang OPT=-O0, or make BUILD=build/san SAN=1.
VERSION  = 0.1.0
PREFIX  ?= /usr/local
DESTDIR ?=
CC      ?= cc
OPT     ?= -O2 -march=x86-64-v2
WARN     = -Wall -Wextra -Wshadow -Wno-unused-parameter -Wmissing-prototypes -Wno-format-truncation
PKGS     = fftw3 gsl lapacke lapack
# SUNDIALS 6.4.1 (Debian libsundials-dev) ships no pkg-config file.
SUNDIALS_LIBS = -lsundials_cvode -lsundials_arkode -lsundials_nvecserial \
                -lsundials_sunlinsoldense -lsundials_sunmatrixdense \
                -lsundials_sunnonlinsolfixedpoint
CPPFLAGS_ALL = -Ilib -DDL_VERSION='"$(VERSION)"' $(shell pkg-config --cflags $(PKGS))
# SLICOT (Debian libslicot-dev, Fortran, no pkg-config file): lib/riccati.c only.
SLICOT_LIBS = -lslicot
LDLIBS_ALL   = $(SUNDIALS_LIBS) $(SLICOT_LIBS) $(shell pkg-config --libs $(PKGS)) -lm
ifeq ($(SAN),1)
OPT      = -O1 -g -fno-omit-frame-pointer
# GCC's "undefined" leaves out float-cast-overflow (a double outside an
# integer type's range converted to it: issue 10, fault L); named here.
SANFLAGS = -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow
endif
# The libFuzzer build (mk/harden.mk, make fuzz): clang, instrumented for
# coverage and checked by ASan and UBSan; the text line cap lowered to 4 kB
# so that the fuzzer's short inputs reach the over-long-line paths.
ifeq ($(SAN),fuzz)
OPT      = -O1 -g -fno-omit-frame-pointer
SANFLAGS = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
WARN    += -Wno-unknown-warning-option
CPPFLAGS_ALL += -DDL_LINE_MAX=4096
endif
CFLAGS_ALL  = -std=c11 -D_DEFAULT_SOURCE $(OPT) -g $(WARN) $(SANFLAGS) $(CFLAGS)
LDFLAGS_ALL = $(SANFLAGS) $(LDFLAGS)
