# --- Section 4: solitary-wave run-up on a ramp, a plain and a cliff (Fig. 4) ------------------
# RU_H: smoothing length (the paper: 0.01 m); RES=coarse gives 0.02 m. The run goes to
# results/runup/h_<RU_H>/run (made again when the case file changes; RU_RUN/done marks a finished run); `make runup` then writes
# results/runup/: fig4*.png (snapshots around the strike on the cliff), gauges.png, summary.md
# (incident wave height over the flat part before the ramp, run-up on the cliff, time of the
# first strike).
RU      = $(RESULTS)/runup
RU_H   ?= $(if $(filter coarse,$(RES)),0.02,0.01)
RU_GX   = $(shell awk 'BEGIN{print 4.5 - 0.5 * $(RU_H)}')
RU_RUN  = $(RU)/h_$(RU_H)/run
.PHONY: runup
.PRECIOUS: $(RU)/h_%/run/done

$(RU)/h_%/run/done: pipelines/runup/runup.toml | build
	@mkdir -p $(RU)/h_$*
	$(BIN)/sphgeom $< -o $(RU)/h_$*/case.h5 --set resolution.h=$* \
	  --set 'monitor[0].point=[$(shell awk 'BEGIN{print 4.5 - 0.5 * $*}'), 0.3]' > $(RU)/h_$*/sphgeom.txt
	$(BIN)/sphrun $(RU)/h_$*/case.h5 -o $(RU)/h_$*/run -q $(SPHRUN_T)
	@touch $@

runup: $(RU_RUN)/done
	@rm -f $(RU)/fig4*.png
	$(BIN)/sphpost monitors $(RU_RUN)
	$(BIN)/sphpost wave $(RU_RUN) -o $(RU)/wave.csv --depth 0.21 --x-min 0.5 --x-max 2.95 \
	  --window-min 1.0 --window-max 2.4 --summary $(RU)/wave_summary.csv > $(RU)/wave_summary.txt
	gnuplot -e "cliff='$(RU_RUN)/monitors/cliff_gauge.csv'; toe='$(RU_RUN)/monitors/toe_gauge.csv'; out='$(RU)/gauges.png'" \
	  pipelines/runup/gauge.gp
	@ts=$$(awk -F, 'NR > 1 && $$2 != "nan" {print $$1; exit}' $(RU_RUN)/monitors/cliff_gauge.csv); \
	  [ -n "$$ts" ] || { echo "runup: the wave never reached the cliff gauge"; exit 1; }; \
	  tend=$$(awk -F, 'NR > 1 {t = $$1} END {print t}' $(RU_RUN)/energy.csv); \
	  tm=$$(awk -F, 'NR > 1 && $$2 != "nan" && $$2 > m {m = $$2; t = $$1} END {print t}' $(RU_RUN)/monitors/cliff_gauge.csv); \
	  for k in a:m:-0.6 b:s:0 c:m:0 d:m:0.4 e:m:0.8 f:m:1.2; do \
	    l=$${k%%:*}; r=$${k#*:}; dt=$${r#*:}; r=$${r%%:*}; b=$$tm; lab="highest run-up"; \
	    [ $$r = s ] && { b=$$ts; lab="first strike"; }; \
	    t=$$(awk -v s=$$b -v d=$$dt -v e=$$tend 'BEGIN{t = s + d; if (t > e) t = e; printf "%.2f", int(t / 0.02 + 0.5) * 0.02}'); \
	    f=$$(awk -v t=$$t 'BEGIN{printf "%06d", t / 0.02 + 0.5}'); \
	    $(BIN)/sphpost csv $(RU_RUN)/frames/frame_$$f.h5 -o $(RU)/fig4$${l}.csv; \
	    gnuplot -e "in='$(RU)/fig4$${l}.csv'; out='$(RU)/fig4$${l}_t$$t.png'; ttl='Fig. 4$$l: t = $$t s ($$lab + $$dt s), M = 35 kg, h = $(RU_H) m'" \
	      pipelines/runup/snapshot.gp; \
	    rm -f $(RU)/fig4$${l}.csv; \
	  done
	@awk -F, -v h=$(RU_H) -v gx=$(RU_GX) \
	  'FNR == 1 {file++; next} \
	   file == 1 && FNR == 2 {A = $$1; Ad = $$2; Astd = $$3; nfr = $$4; c = $$5; c10 = $$6; lev = $$7; And = $$8} \
	   file == 2 && $$2 != "nan" {if (ts == "") ts = $$1; if ($$2 > emax) {emax = $$2; tmax = $$1}} \
	   file == 3 {t = $$1} \
	   file == 4 && /^done:/ {wall = $$0} file == 4 && /^bench:/ {split($$0, b, " "); np = b[3]} \
	   END { \
	     print "# Solitary-wave run-up (Section 4, Fig. 4)\n"; \
	     printf "h = %s m (%s particles, %s); the case: pipelines/runup/runup.toml.\n\n", h, np, wall; \
	     print "| quantity | sphcoast | paper / experiment |"; print "|---|---|---|"; \
	     printf "| incident wave height A over x = 1.0-2.4 m (flat bottom, before the ramp), above the still level %.4f m measured at t = 0 | %.4f m (A/d = %.3f; above the nominal d = 0.21 m: A/d = %.3f; std %.4f m, %d frames; celerity %.3f m/s, eq. (10) %.3f m/s) | 0.088 m (A/d = 0.42; Monaghan & Kos 1999) |\n", lev, A, Ad, And, Astd, nfr, c, c10; \
	     printf "| first strike on the cliff (gauge at x = %s m reads water) | t = %.3f s | Fig. 4b |\n", gx, ts; \
	     printf "| maximum run-up on the cliff (highest surface at the gauge) | y = %.4f m, %.4f m above the plain, at t = %.3f s | Fig. 4c (not given as a number) |\n", emax, emax - 0.21, tmax; \
	     print "\nThe gauge is the fluid-fraction surface (C = 0.5) on the vertical 0.5 dx in front of the end wall; a thin jet or spray with C < 0.5 is not counted, so the run-up of the splash tip is higher than this figure."; \
	     printf "Snapshots: fig4a-f_t*.png (highest run-up -0.6 s; first strike; highest run-up +0, +0.4, +0.8, +1.2 s); water levels: gauges.png; monitors: h_%s/run/monitors/*.csv.\n", h }' \
	  $(RU)/wave_summary.csv $(RU_RUN)/monitors/cliff_gauge.csv $(RU_RUN)/energy.csv $(RU_RUN)/run.log > $(RU)/summary.md
	@cat $(RU)/summary.md
