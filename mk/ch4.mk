# mk/ch4.mk: seed chapter 4 figures (issue 4): natural frequencies of the
# linearised periodic driveline against delta0 (Figs. 4.1-4.4), Campbell
# diagrams and stability maps.  Every sweep is one make job, scripts/ch4-sweep
# (the file name says which sweep): one natfreq process for a Floquet or
# Hill curve, a loop of processes for the seed form; so `make -j2
# figures-ch4` runs the curves in parallel.  docs/ch4.md has the choices
# (Omega = 300 rad/s, H = 8, grids) and the results.
CH4     := $(OUT)/ch4
CH4_FIG := $(FIG)
CH4_DEP := $(BUILD)/bin/natfreq $(BUILD)/bin/linearize $(BUILD)/bin/harmonic-balance scripts/ch4-sweep $(PARS)
CH4_METH := floquet hill seed

# figure : case : model : Table 3.x for the stars
CH4_FIGS := 4.1:super:3dof:3.3 4.2:sub:3dof:3.3 4.3:super:2dof:3.4 4.4:sub:2dof:3.4
ch4_w = $(call field,$1,$2)

$(CH4)/curve/%.txt: $(CH4_DEP)
	BIN=$(BUILD)/bin scripts/ch4-sweep $@
$(CH4)/campbell/%.txt: $(CH4_DEP)
	BIN=$(BUILD)/bin scripts/ch4-sweep $@
$(CH4)/stab/%.txt: $(CH4_DEP)
	BIN=$(BUILD)/bin scripts/ch4-sweep $@

# Stars: the critical-frequency tables $(TABLES)/table-3.3.txt, 3.4 when
# they exist (mk/ch3-freq.mk makes them; absent tables give figures without
# stars).  Deliberately not a prerequisite: that would rebuild every ch3
# simulation the tables come from.  After a new table, make -B the figure.
# When this make builds the tables anyway (`make figures tables`), the
# figures wait for them (order only), so that they have their stars
# whatever the order make runs the jobs in.
CH4_WAIT := $(filter tables table-3.3 table-3.4,$(MAKECMDGOALS))
define ch4_fig
$(CH4_FIG)/fig-$(call ch4_w,$1,1).png: $(foreach t,$(CH4_METH),$(CH4)/curve/$(call ch4_w,$1,2)-$(call ch4_w,$1,3)-$t.txt) \
    plots/natfreq.gp scripts/ch4-stars $(if $(CH4_WAIT),| $(TABLES)/table-$(call ch4_w,$1,4).txt)
	@mkdir -p $(CH4_FIG) $(CH4)
	scripts/ch4-stars $(TABLES)/table-$(call ch4_w,$1,4).txt $(call ch4_w,$1,2) > $(CH4)/stars-$(call ch4_w,$1,1).txt
	$(GP) -e "fl='$(CH4)/curve/$(call ch4_w,$1,2)-$(call ch4_w,$1,3)-floquet.txt'; \
	  hill='$(CH4)/curve/$(call ch4_w,$1,2)-$(call ch4_w,$1,3)-hill.txt'; \
	  seed='$(CH4)/curve/$(call ch4_w,$1,2)-$(call ch4_w,$1,3)-seed.txt'; \
	  stars='$(CH4)/stars-$(call ch4_w,$1,1).txt'; m=$(if $(findstring 3dof,$1),2,1); out='$$@'; \
	  ttl='Fig. $(call ch4_w,$1,1): $(call ch4_w,$1,3) natural frequencies, $(call ch4_w,$1,2)critical, Omega = 300 rad/s'" plots/natfreq.gp
CH4_PNG += $(CH4_FIG)/fig-$(call ch4_w,$1,1).png
endef
$(foreach f,$(CH4_FIGS),$(eval $(call ch4_fig,$f)))

$(CH4_FIG)/campbell-%.png: $(CH4)/campbell/%-floquet.txt $(CH4)/campbell/%-hill.txt plots/campbell.gp
	@mkdir -p $(CH4_FIG)
	$(GP) -e "fl='$<'; hill='$(word 2,$^)'; out='$@'; ttl='Campbell diagram, 3-DOF $*critical, delta0 = 15 deg'" plots/campbell.gp

# Stability map: one job per Omega column, assembled into pm3d blocks.
CH4_STAB_W := $(shell seq 40 40 600)
$(CH4)/stability-%.txt: $(foreach w,$(CH4_STAB_W),$(CH4)/stab/%-w$w.txt)
	for f in $^; do w=$${f##*-w}; w=$${w%.txt}; \
	  awk -v w=$$w '!/^#/ && NF { print w, $$0 }' $$f; echo; done > $@.tmp && mv $@.tmp $@
$(CH4_FIG)/stability-%.png: $(CH4)/stability-%.txt plots/stability.gp
	@mkdir -p $(CH4_FIG)
	$(GP) -e "in='$<'; out='$@'; ttl='Stability map, 3-DOF $*critical (Floquet)'" plots/stability.gp

# the sweeps are made by pattern rules: keep them (not intermediate)
.SECONDARY: $(CH4)/stability-super.txt $(CH4)/stability-sub.txt \
            $(foreach c,super sub,$(foreach t,floquet hill,$(CH4)/campbell/$c-$t.txt) \
            $(foreach w,$(CH4_STAB_W),$(CH4)/stab/$c-w$w.txt))

CH4_PNG += $(CH4_FIG)/campbell-super.png $(CH4_FIG)/campbell-sub.png $(CH4_FIG)/stability-super.png $(CH4_FIG)/stability-sub.png
figures-ch4: $(CH4_PNG)
figures: figures-ch4
.PHONY: figures-ch4
