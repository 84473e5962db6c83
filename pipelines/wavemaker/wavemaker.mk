# --- Wave makers (issue 23): a piston solitary-wave generator (Goring 1978) in a 2D flume --------
# WM_HD: the wave heights H/d to make (d = 0.2 m); WM_RES: the resolutions d/h (20; "20 40" adds
# h = d/40 in a flume shortened to 4.5 m with its gauges at 5, 10, 15 d and time.end = 3.6 s,
# 36 k particles, about 25 min of one core per run). Each run goes to results/wavemaker/sol_<H/d>_<d/h>/
# (made again when the case file changes; done marks a finished run). `make wavemaker` then
# writes results/wavemaker/solitary.md (height, celerity, shape at four gauges against eqs. 9-10)
# and solitary_<H/d>_<d/h>.png (the gauges' records against eq. 9).
WM      = $(RESULTS)/wavemaker
WM_D    = 0.2
WM_HD  ?= 0.1 0.3
WM_RES ?= 20
WM_SOL  = $(foreach a,$(WM_HD),$(foreach n,$(WM_RES),$(WM)/sol_$(a)_$(n)/done))
WM_SHORT = --set domain.max=[4.6,0.8] --set wall[1].point=[4.5,0] --set fluid[0].max=[4.5,0.2] --set time.end=3.6
.PHONY: wavemaker wavemaker-solitary
.PRECIOUS: $(WM)/sol_%/done

$(WM)/sol_%/done: pipelines/wavemaker/piston_solitary.toml | build
	@mkdir -p $(@D)
	s='$*'; hd=$${s%_*}; n=$${s#*_}; \
	  h=$$(awk -v n=$$n 'BEGIN{print $(WM_D) / n}'); H=$$(awk -v a=$$hd 'BEGIN{print a * $(WM_D)}'); \
	  short=; [ $$n -ge 40 ] && short="$(WM_SHORT)"; \
	  $(BIN)/sphgeom $< -o $(@D)/case.h5 --set resolution.h=$$h --set body[0].wave_height=$$H \
	    --set body[0].depth=$(WM_D) $$short > $(@D)/sphgeom.txt && \
	  rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

# WM_3D=1 adds the narrow 3D flume (piston_solitary3d.toml, 0.05 m wide, 4.5 m long) at each H/d
# and d/h: results/wavemaker/sol3d_<H/d>_<d/h>/ (H/d = 0.3 at d/20: 39.7 k particles, about 15 min
# of one core).
WM_SOL3D = $(if $(WM_3D),$(foreach a,$(WM_HD),$(foreach n,$(WM_RES),$(WM)/sol3d_$(a)_$(n)/done)))
.PRECIOUS: $(WM)/sol3d_%/done

$(WM)/sol3d_%/done: pipelines/wavemaker/piston_solitary3d.toml | build
	@mkdir -p $(@D)
	s='$*'; hd=$${s%_*}; n=$${s#*_}; \
	  h=$$(awk -v n=$$n 'BEGIN{print $(WM_D) / n}'); H=$$(awk -v a=$$hd 'BEGIN{print a * $(WM_D)}'); \
	  $(BIN)/sphgeom $< -o $(@D)/case.h5 --set resolution.h=$$h --set body[0].wave_height=$$H \
	    --set body[0].depth=$(WM_D) > $(@D)/sphgeom.txt && \
	  rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

wavemaker-solitary: $(WM_SOL) $(WM_SOL3D)
	bash pipelines/wavemaker/solitary_summary.sh $(WM) $(WM_D) $(patsubst $(WM)/sol_%/done,%,$(WM_SOL)) \
	  $(patsubst $(WM)/sol3d_%/done,3d_%,$(WM_SOL3D)) > $(WM)/solitary.md
	@cat $(WM)/solitary.md

wavemaker: wavemaker-solitary wavemaker-regular wavemaker-initial wavemaker-slosh

# --- regular waves from a piston, with and without the absorbing zone ----------------------------
# results/wavemaker/reg_absorber/ (the case as it is) and reg_wall/ (its [[absorber]] removed);
# `make wavemaker-regular` writes results/wavemaker/regular.md (two-gauge incident height and
# reflection coefficient) and regular.png (a gauge's record in both runs). About 8 min of one
# core per run at h = d/20.
# results/wavemaker/reg_flap/: the same flume and waves from a flap hinged at the bed (flap_regular.toml).
# reg_delta/, reg_flap_delta/: the piston and the flap with delta-SPH 0.1 (physics.delta), whose
# waves lose far less height along the flume.
WM_REG = $(WM)/reg_absorber/done $(WM)/reg_wall/done $(WM)/reg_flap/done $(WM)/reg_delta/done $(WM)/reg_flap_delta/done
.PHONY: wavemaker-regular
.PRECIOUS: $(WM)/reg_%/done

$(WM)/reg_flap/done: pipelines/wavemaker/flap_regular.toml | build
	@mkdir -p $(@D)
	cp $< $(@D)/case.toml
	$(BIN)/sphgeom $(@D)/case.toml -o $(@D)/case.h5 > $(@D)/sphgeom.txt
	rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

$(WM)/reg_flap_delta/done: pipelines/wavemaker/flap_regular.toml | build
	@mkdir -p $(@D)
	$(BIN)/sphgeom $< -o $(@D)/case.h5 --set physics.delta=0.1 > $(@D)/sphgeom.txt
	rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

$(WM)/reg_delta/done: pipelines/wavemaker/piston_regular.toml | build
	@mkdir -p $(@D)
	$(BIN)/sphgeom $< -o $(@D)/case.h5 --set physics.delta=0.1 > $(@D)/sphgeom.txt
	rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

$(WM)/reg_%/done: pipelines/wavemaker/piston_regular.toml | build
	@mkdir -p $(@D)
	if [ '$*' = wall ]; then sed '/^\[\[absorber\]\]/,/^$$/d' $< > $(@D)/case.toml; else cp $< $(@D)/case.toml; fi
	$(BIN)/sphgeom $(@D)/case.toml -o $(@D)/case.h5 > $(@D)/sphgeom.txt
	rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

wavemaker-regular: $(WM_REG)
	bash pipelines/wavemaker/regular_summary.sh $(WM) 0.02 1.0 $(WM_D) 10 15 absorber wall flap delta flap_delta \
	  > $(WM)/regular.md
	gnuplot -e "set terminal pngcairo size 1000,400; set output '$(WM)/regular.png'; set datafile separator ','; \
	  set xlabel 't (s)'; set ylabel 'eta at x = 1.5 m (m)'; set title 'piston regular waves, H = 0.02 m, T = 1 s, h = d/20'; \
	  plot '$(WM)/reg_wall/run/monitors/g150.csv' u 1:2 w l t 'wall at the far end', \
	       '$(WM)/reg_absorber/run/monitors/g150.csv' u 1:2 w l t 'absorbing zone before the wall', \
	       '$(WM)/reg_flap/run/monitors/g150.csv' u 1:2 w l t 'flap, absorbing zone'"
	@cat $(WM)/regular.md

# --- free sloshing in a closed tank: the SPH waves' dispersion apart from a wave maker ----------
# results/wavemaker/slosh_<small|large>_<20|40>/ (a 0.01 or 0.03 m pulse of the paddle, h = d/20 or
# d/40); `make wavemaker-slosh` writes results/wavemaker/slosh.md. About 1 min of one core per d/20
# run, 6 min for d/40.
WM_SLOSH = $(WM)/slosh_small_20/done $(WM)/slosh_large_20/done $(WM)/slosh_small_40/done
.PHONY: wavemaker-slosh
.PRECIOUS: $(WM)/slosh_%/done

$(WM)/slosh_%/done: pipelines/wavemaker/slosh.toml pipelines/wavemaker/slosh_pulse.csv pipelines/wavemaker/slosh_pulse3.csv | build
	@mkdir -p $(@D)
	s='$*'; size=$${s%_*}; n=$${s#*_}; \
	  table=slosh_pulse.csv; [ $$size = large ] && table=slosh_pulse3.csv; \
	  h=$$(awk -v n=$$n 'BEGIN{print $(WM_D) / n}'); \
	  $(BIN)/sphgeom $< -o $(@D)/case.h5 --set resolution.h=$$h --set "body[0].table=\"$$table\"" > $(@D)/sphgeom.txt && \
	  rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

wavemaker-slosh: $(WM_SLOSH)
	bash pipelines/wavemaker/slosh_summary.sh $(WM) $(patsubst $(WM)/slosh_%/done,%,$(WM_SLOSH)) > $(WM)/slosh.md
	@cat $(WM)/slosh.md

# --- a solitary wave from its theory, no paddle ([[fluid]] wave = "solitary") --------------------
# results/wavemaker/init_<H/d>_<d/h>/; `make wavemaker-initial` writes results/wavemaker/initial.md
# (height over 0-10 d of travel, celerity, shape, tail). About 1 min of one core per run at d/20.
WM_INIT = $(foreach a,$(WM_HD),$(foreach n,$(WM_RES),$(WM)/init_$(a)_$(n)/done))
.PHONY: wavemaker-initial
.PRECIOUS: $(WM)/init_%/done

$(WM)/init_%/done: pipelines/wavemaker/initial_solitary.toml | build
	@mkdir -p $(@D)
	s='$*'; hd=$${s%_*}; n=$${s#*_}; \
	  h=$$(awk -v n=$$n 'BEGIN{print $(WM_D) / n}'); H=$$(awk -v a=$$hd 'BEGIN{print a * $(WM_D)}'); \
	  $(BIN)/sphgeom $< -o $(@D)/case.h5 --set resolution.h=$$h --set fluid[0].wave_height=$$H > $(@D)/sphgeom.txt && \
	  rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

wavemaker-initial: $(WM_INIT)
	bash pipelines/wavemaker/initial_summary.sh $(WM) $(WM_D) $(patsubst $(WM)/init_%/done,%,$(WM_INIT)) > $(WM)/initial.md
	@cat $(WM)/initial.md
