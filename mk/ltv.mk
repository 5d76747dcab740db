# mk/ltv.mk: the periodic linear model, Floquet and harmonic balance
# (issue 4).  make bench-ltv runs bench/floquet_bench.sh (not a test).
bench: bench-ltv
bench-ltv: all
	bench/floquet_bench.sh $(BUILD)/bin
.PHONY: bench-ltv
