# mk/common.mk: the names the experiment files share.  Read first (the
# Makefile's include list is ordered); every other mk file may use these.
#
#   OUT      the output tree of every experiment (default out; make OUT=/tmp/o
#            puts a whole reproduction elsewhere, scripts/bench-experiments does)
#   RUN      chapter 3 spin-ups, one file per run (scripts/run-case decodes
#            the name): mk/ch3.mk makes them, ch3-freq.mk and headline.mk read them
#   FIG      the figures, TABLES the tables
#   GP       gnuplot
#   PAR_super, PAR_sub  the two parameter sets of seed Table 3.1; PARS both
OUT    ?= out
RUN    := $(OUT)/ch3/run
FIG    := $(OUT)/figures
TABLES := $(OUT)/tables
GP     := gnuplot
PAR_super := datasets/params/supercritical.par
PAR_sub   := datasets/params/subcritical.par
PARS      := $(PAR_super) $(PAR_sub)

# The experiment lists are words of colon-separated fields, e.g.
# 3.05:super-3dof-d15 (figure : run): $(call field,WORD,N) is field N.
field = $(word $2,$(subst :, ,$1))
# 1 when a run name is a 2-DOF run (no lateral motion), else 0
twodof = $(if $(findstring -2dof-,$1),1,0)
