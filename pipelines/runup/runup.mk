# --- Section 4: solitary-wave run-up on a ramp, a plain and a cliff (Fig. 4) ------------------
# RU_H: smoothing length (the paper: 0.01 m); RES=coarse gives 0.02 m. Writes results/runup/:
# fig4_*.png (snapshots around the first strike), gauges.png, summary.md (incident wave height
# over the flat part before the ramp, run-up on the cliff, time of the first strike).
RU      = $(RESULTS)/runup
RU_H   ?= $(if $(filter coarse,$(RES)),0.02,0.01)
RU_GX   = $(shell awk 'BEGIN{print 4.5 - 0.5 * $(RU_H)}')
.PHONY: runup

runup: build
	@mkdir -p $(RU)
	$(BIN)/sphgeom pipelines/runup/runup.toml -o $(RU)/case.h5 --set resolution.h=$(RU_H) \
	  --set 'monitor[0].point=[$(RU_GX), 0.3]' > $(RU)/sphgeom.txt
	$(BIN)/sphrun $(RU)/case.h5 -o $(RU)/run -q
	$(BIN)/sphpost monitors $(RU)/run
	$(BIN)/sphpost wave $(RU)/run -o $(RU)/wave.csv --depth 0.21 --x-min 0.5 --x-max 2.95 \
	  --window-min 1.0 --window-max 2.4 --summary $(RU)/wave_summary.csv > $(RU)/wave_summary.txt
	gnuplot -e "cliff='$(RU)/run/monitors/cliff_gauge.csv'; toe='$(RU)/run/monitors/toe_gauge.csv'; out='$(RU)/gauges.png'" \
	  pipelines/runup/gauge.gp
	@ts=$$(awk -F, 'NR > 1 && $$2 != "nan" {print $$1; exit}' $(RU)/run/monitors/cliff_gauge.csv); \
	  [ -n "$$ts" ] || { echo "runup: the wave never reached the cliff gauge"; exit 1; }; \
	  tend=$$(awk -F, 'NR > 1 {t = $$1} END {print t}' $(RU)/run/energy.csv); \
	  for k in a:-0.4 b:0 c:0.2 d:0.6 e:1.0 f:1.4; do \
	    l=$${k%%:*}; dt=$${k#*:}; \
	    t=$$(awk -v s=$$ts -v d=$$dt -v e=$$tend 'BEGIN{t = s + d; if (t > e) t = e; printf "%.2f", int(t / 0.02 + 0.5) * 0.02}'); \
	    f=$$(awk -v t=$$t 'BEGIN{printf "%06d", t / 0.02 + 0.5}'); \
	    $(BIN)/sphpost csv $(RU)/run/frames/frame_$$f.h5 -o $(RU)/fig4$${l}.csv; \
	    gnuplot -e "in='$(RU)/fig4$${l}.csv'; out='$(RU)/fig4$${l}_t$$t.png'; ttl='Fig. 4$$l: t = $$t s (first strike + $$dt s), M = 35 kg, h = $(RU_H) m'" \
	      pipelines/runup/snapshot.gp; \
	    rm -f $(RU)/fig4$${l}.csv; \
	  done
	@awk -F, -v h=$(RU_H) -v gx=$(RU_GX) \
	  'FNR == 1 {file++; next} \
	   file == 1 && FNR == 2 {A = $$1; Ad = $$2; Astd = $$3; nfr = $$4; c = $$5; c10 = $$6} \
	   file == 2 && $$2 != "nan" {if (ts == "") ts = $$1; if ($$2 > emax) {emax = $$2; tmax = $$1}} \
	   file == 3 {t = $$1} \
	   file == 4 && /^done:/ {wall = $$0} file == 4 && /^bench:/ {split($$0, b, " "); np = b[3]} \
	   END { \
	     print "# Solitary-wave run-up (Section 4, Fig. 4)\n"; \
	     printf "h = %s m (%s particles, %s); the case: pipelines/runup/runup.toml.\n\n", h, np, wall; \
	     print "| quantity | sphcoast | paper / experiment |"; print "|---|---|---|"; \
	     printf "| incident wave height A over x = 1.0-2.4 m (flat bottom, before the ramp) | %.4f m (A/d = %.3f, std %.4f m, %d frames; celerity %.3f m/s, eq. (10) %.3f m/s) | 0.088 m (Monaghan & Kos 1999) |\n", A, Ad, Astd, nfr, c, c10; \
	     printf "| first strike on the cliff (gauge at x = %s m reads water) | t = %.3f s | Fig. 4b |\n", gx, ts; \
	     printf "| maximum run-up on the cliff (highest surface at the gauge) | y = %.4f m, %.4f m above the plain, at t = %.3f s | Fig. 4c (not given as a number) |\n", emax, emax - 0.21, tmax; \
	     print "\nThe gauge is the fluid-fraction surface (C = 0.5) on the vertical 0.5 dx in front of the end wall; a thin jet or spray with C < 0.5 is not counted, so the run-up of the splash tip is higher than this figure."; \
	     print "Snapshots: fig4a-f_t*.png (first strike -0.4, 0, +0.2, +0.6, +1.0, +1.4 s); water levels: gauges.png; monitors: run/monitors/*.csv." }' \
	  $(RU)/wave_summary.csv $(RU)/run/monitors/cliff_gauge.csv $(RU)/run/energy.csv $(RU)/run/run.log > $(RU)/summary.md
	@cat $(RU)/summary.md
