# mk/ch3-freq.mk: seed Tables 3.3, 3.4 (first lateral and torsional
# critical-frequency peaks) and the spectrograms Figs. 3.32-3.46 (3-DOF) and
# 3.61-3.72 (2-DOF), from the simulate runs of mk/ch3.mk ($(RUN)/*.txt).
# Every spectrogram, ridge overlay and peak extraction is its own make job:
#   out/ch3/spec/<run>-<col>.txt   stft of twist or deltah (dB psd)
#   out/ch3/freq/<run>-tor.txt     ridges --summary median: torsional peak
#   out/ch3/freq/<run>-lat.txt     ridges --summary max: lateral peak (3-DOF)
#   out/ch3/freq/<run>-ridge.txt   per-frame torsional ridge, 2x/4x lines
# The rule and its reasons: docs/ch3-frequencies.md.
#   make -j2 table-3.3 table-3.4 figures-spec
# RUN, FIG, TABLES, GP, PARS, field, twodof: mk/common.mk.
CF_SPEC := $(OUT)/ch3/spec
CF_FREQ := $(OUT)/ch3/freq
# seed resolution: hann, 2048 points at 1 kHz (0.488 Hz bins); hop 512 (0.512 s)
CF_STFT := --nperseg 2048 --noverlap 1536 --db --digits 7
# Natural frequencies at delta0 -> 0 (Hz), per case: torsional f_t0 and
# lateral f_l0 from natfreq (scripts/ch3-f0; 0.1 Hz, a fifth of a bin).
# Bands f0/2 .. 1.05 f0 (the frequencies only fall with delta0; the half
# keeps out the 1x line and, for torsion, the 4x line and the lateral mode):
# $(call cf_band,RUN,torsional|lateral) in a recipe.
CF_F0 := $(CF_FREQ)/f0-super.txt $(CF_FREQ)/f0-sub.txt
$(CF_FREQ)/f0-%.txt: $(BUILD)/bin/natfreq scripts/ch3-f0 $(PARS)
	@mkdir -p $(@D)
	BIN=$(BUILD)/bin scripts/ch3-f0 $(PAR_$*) > $@.tmp && mv $@.tmp $@
cf_band = $$(awk '$$1 == "$2" { printf "%g:%g", $$3 / 2, 1.05 * $$3 }' $(CF_FREQ)/f0-$(call cf_case,$1).txt)
# the captured steady part: the last CF_LAST seconds of each run
CF_LAST := 20
cf_case = $(firstword $(subst -, ,$1))
cf_num  = $(call field,$1,1)
cf_run  = $(call field,$1,2)

$(CF_SPEC)/%-twist.txt: $(RUN)/%.txt $(BUILD)/bin/stft
	@mkdir -p $(@D)
	$(BUILD)/bin/stft -c twist $(CF_STFT) -o $@ $<
$(CF_SPEC)/%-deltah.txt: $(RUN)/%.txt $(BUILD)/bin/stft
	@mkdir -p $(@D)
	$(BUILD)/bin/stft -c deltah $(CF_STFT) -o $@ $<
$(CF_FREQ)/%-tor.txt: $(CF_SPEC)/%-twist.txt $(RUN)/%.txt $(BUILD)/bin/ridges $(CF_F0)
	@mkdir -p $(@D)
	$(BUILD)/bin/ridges --band $(call cf_band,$*,torsional) --speed $(RUN)/$*.txt --speed-col dthetaL \
	  --orders 2,4 --summary median --last $(CF_LAST) -o $@ $<
$(CF_FREQ)/%-lat.txt: $(CF_SPEC)/%-deltah.txt $(RUN)/%.txt $(BUILD)/bin/ridges $(CF_F0)
	@mkdir -p $(@D)
	$(BUILD)/bin/ridges --band $(call cf_band,$*,lateral) --speed $(RUN)/$*.txt --speed-col dthetaL \
	  --orders 2,4,6,8 --summary max -o $@ $<
$(CF_FREQ)/%-ridge.txt: $(CF_SPEC)/%-twist.txt $(RUN)/%.txt $(BUILD)/bin/ridges $(CF_F0)
	@mkdir -p $(@D)
	$(BUILD)/bin/ridges --band $(call cf_band,$*,torsional) --speed $(RUN)/$*.txt --speed-col dthetaL \
	  --orders 2,4 --digits 7 -o $@ $<

CF_D := 15 20 25 30 35 40
CF_33 := $(foreach c,super sub,$(foreach d,$(CF_D),$(CF_FREQ)/$c-3dof-d$d-tor.txt $(CF_FREQ)/$c-3dof-d$d-lat.txt))
CF_34 := $(foreach c,super sub,$(foreach d,$(CF_D),$(CF_FREQ)/$c-2dof-d$d-tor.txt))
$(TABLES)/table-3.3.txt: $(CF_33) scripts/ch3-freq-table
	@mkdir -p $(@D)
	scripts/ch3-freq-table 3.3 $(CF_33) > $@
$(TABLES)/table-3.4.txt: $(CF_34) scripts/ch3-freq-table
	@mkdir -p $(@D)
	scripts/ch3-freq-table 3.4 $(CF_34) > $@

# figure number : run (the seed's captions: passage 10, 11, 12, 13 deg)
CF_FIGS := \
 3.32:super-3dof-d10 3.33:super-3dof-d11 3.34:super-3dof-d15 3.35:super-3dof-d20 \
 3.36:super-3dof-d25 3.37:super-3dof-d30 3.38:super-3dof-d35 3.39:super-3dof-d40 \
 3.40:sub-3dof-d12 3.41:sub-3dof-d13 3.42:sub-3dof-d15 3.43:sub-3dof-d20 \
 3.44:sub-3dof-d25 3.45:sub-3dof-d35 3.46:sub-3dof-d40 \
 3.61:super-2dof-d15 3.62:super-2dof-d20 3.63:super-2dof-d25 3.64:super-2dof-d30 \
 3.65:super-2dof-d35 3.66:super-2dof-d40 \
 3.67:sub-2dof-d15 3.68:sub-2dof-d20 3.69:sub-2dof-d25 3.70:sub-2dof-d30 \
 3.71:sub-2dof-d35 3.72:sub-2dof-d40

# 3-DOF: deltah and twist panels; 2-DOF (no lateral motion): twist only
define cf_fig
$(FIG)/fig-$(call cf_num,$1).png: $(if $(findstring -2dof-,$(call cf_run,$1)),,$(CF_SPEC)/$(call cf_run,$1)-deltah.txt) \
  $(CF_SPEC)/$(call cf_run,$1)-twist.txt $(CF_FREQ)/$(call cf_run,$1)-ridge.txt plots/spectrogram.gp
	@mkdir -p $(FIG)
	$(GP) -e "pre='$(CF_SPEC)/$(call cf_run,$1)'; rdg='$(CF_FREQ)/$(call cf_run,$1)-ridge.txt'; out='$$@'; twodof=$(call twodof,$(call cf_run,$1)); ttl='Fig. $(call cf_num,$1): $(call cf_run,$1)'" plots/spectrogram.gp
CF_PNG += $(FIG)/fig-$(call cf_num,$1).png
endef
$(foreach f,$(CF_FIGS),$(eval $(call cf_fig,$f)))

table-3.3: $(TABLES)/table-3.3.txt
table-3.4: $(TABLES)/table-3.4.txt
figures-spec: $(CF_PNG)
tables: table-3.3 table-3.4
figures: figures-spec
.PHONY: table-3.3 table-3.4 figures-spec
.SECONDARY: $(foreach f,$(CF_FIGS),$(CF_SPEC)/$(call cf_run,$f)-twist.txt $(CF_SPEC)/$(call cf_run,$f)-deltah.txt)

# the small figures docs/ch3-frequencies.md shows (committed; not in figures)
docs/figures/ch3freq-table.png: $(TABLES)/table-3.3.txt $(TABLES)/table-3.4.txt $(CF_F0) plots/ch3freq.gp
	$(GP) -e "t33='$(TABLES)/table-3.3.txt'; t34='$(TABLES)/table-3.4.txt'; f0='$(CF_F0)'; out='$@'" plots/ch3freq.gp
docs/figures/ch3freq-%.png: $(CF_SPEC)/%-twist.txt $(CF_SPEC)/%-deltah.txt $(CF_FREQ)/%-ridge.txt plots/spectrogram.gp
	$(GP) -e "pre='$(CF_SPEC)/$*'; rdg='$(CF_FREQ)/$*-ridge.txt'; out='$@'; small=1; fmax=250; ttl='$*'" plots/spectrogram.gp
docs-ch3freq: docs/figures/ch3freq-table.png docs/figures/ch3freq-super-3dof-d15.png docs/figures/ch3freq-sub-3dof-d40.png
.PHONY: docs-ch3freq
