# --- A steady current over a flat bed (issue 23): an [[inflow]] and a velocity outlet ------------
# results/current/<variant>/: the case as it is (repulsive: the bed of eq. 6, the leapfrog), dummy
# (physics.boundary = "dummy": a bed that carries the fluid's pressure and, through the viscosity,
# its friction), verlet (time.scheme = "verlet"), 3d (current3d.toml: a 0.1 m wide 3D channel at
# h = 0.02); CUR_FINE=1 adds fine (h = 0.005, d/20: about 10 min). About 70 s of one core per run at h = 0.01. `make current` writes
# results/current/current.md (levels and velocities over t = 10-20 s against the water at rest
# and U, the mass ledgers) and current.png (the level and velocity at x = 1 m in time).
CUR = $(RESULTS)/current
CUR_VARIANTS = repulsive dummy verlet 3d $(if $(CUR_FINE),fine)
CUR_SET_repulsive =
CUR_SET_dummy = --set 'physics.boundary="dummy"'
CUR_SET_verlet = --set 'time.scheme="verlet"'
CUR_SET_fine = --set resolution.h=0.005
.PHONY: current
.PRECIOUS: $(CUR)/%/done

$(CUR)/3d/done: pipelines/current/current3d.toml | build
	@mkdir -p $(@D)
	$(BIN)/sphgeom $< -o $(@D)/case.h5 > $(@D)/sphgeom.txt
	rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

$(CUR)/%/done: pipelines/current/current.toml | build
	@mkdir -p $(@D)
	$(BIN)/sphgeom $< -o $(@D)/case.h5 $(CUR_SET_$*) > $(@D)/sphgeom.txt
	rm -rf $(@D)/run && $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -q $(SPHRUN_T)
	@touch $@

current: $(foreach v,$(CUR_VARIANTS),$(CUR)/$(v)/done)
	bash pipelines/current/current_summary.sh 0.2 10 20 $(foreach v,$(CUR_VARIANTS),$(CUR)/$(v)/run) > $(CUR)/current.md
	@cat $(CUR)/current.md
	gnuplot -e "set terminal pngcairo size 1000,600; set output '$(CUR)/current.png'; set datafile separator ','; \
	  set multiplot layout 2,1; set xlabel 't (s)'; set ylabel 'level at x = 1 m (m)'; \
	  set title 'steady current, U = 0.2 m/s, d = 0.1 m: inflow at x = 0, velocity outlet at 1.9-2 m'; \
	  plot $(foreach v,$(CUR_VARIANTS),'$(CUR)/$(v)/run/monitors/g10.csv' every ::1 using 1:2 with lines title '$(v)',); \
	  set ylabel 'u at x = 1 m, z = 0.05 m (m/s)'; unset title; \
	  plot $(foreach v,$(CUR_VARIANTS),'$(CUR)/$(v)/run/monitors/u10.csv' every ::1 using 1:2 with lines title '$(v)',) 0.2 title 'U' dt 2"
