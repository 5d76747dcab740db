# mk/sommerfeld.mk: torque-speed characteristics Tm_req(Omega) of the
# periodic orbits (tools/sommerfeld.c), one curve per make job, and the
# figure that sets them against the seed's drive torque.
TQ      := $(OUT)/ch3/tq
TQ_D    := 5 9.3 10 15 20 30 40
TQ_RUNS := $(foreach c,super sub,$(foreach d,$(TQ_D),$(TQ)/$c-d$d.txt))

$(TQ)/super-d%.txt: $(BUILD)/bin/sommerfeld $(PAR_super)
	@mkdir -p $(@D)
	$(BUILD)/bin/sommerfeld -p $(PAR_super) --set delta0_deg=$* --from 20 --to 600 --step 4 -o $@
$(TQ)/sub-d%.txt: $(BUILD)/bin/sommerfeld $(PAR_sub)
	@mkdir -p $(@D)
	$(BUILD)/bin/sommerfeld -p $(PAR_sub) --set delta0_deg=$* --from 20 --to 400 --step 4 -o $@

$(FIG)/sommerfeld-super.png: $(foreach d,$(TQ_D),$(TQ)/super-d$d.txt) plots/sommerfeld.gp
	@mkdir -p $(@D)
	$(GP) -e "pre='$(TQ)/super-d'; ds='$(TQ_D)'; out='$@'; tm=31.168; ttl='Supercritical: torque sustaining the steady rotation'" plots/sommerfeld.gp
$(FIG)/sommerfeld-sub.png: $(foreach d,$(TQ_D),$(TQ)/sub-d$d.txt) plots/sommerfeld.gp
	@mkdir -p $(@D)
	$(GP) -e "pre='$(TQ)/sub-d'; ds='$(TQ_D)'; out='$@'; tm=31.168; ttl='Subcritical: torque sustaining the steady rotation'" plots/sommerfeld.gp

# predicted capture speed and peak of every curve
$(TABLES)/sommerfeld.txt: $(TQ_RUNS)
	@mkdir -p $(@D)
	{ echo "# tool = mk/sommerfeld.mk"; \
	  echo "# columns: curve peak_Tm_req[N*m] peak_Omega[rad/s] capture_Omega[rad/s]"; \
	  for f in $(TQ_RUNS); do \
	    awk -v c=$$(basename $$f .txt) '/^# peak_Tm_req = /{p=$$4} /^# peak_Omega = /{w=$$4} /^# capture_Omega = /{k=$$4} END{print c, p, w, (k ~ /^[0-9]/ ? k : "passes")}' $$f; \
	  done; } > $@

figures-sommerfeld: $(FIG)/sommerfeld-super.png $(FIG)/sommerfeld-sub.png
table-sommerfeld: $(TABLES)/sommerfeld.txt
figures: figures-sommerfeld
tables: table-sommerfeld
.PHONY: figures-sommerfeld table-sommerfeld
