# Benchmark figures (issue 4): never fails on a timing.
#   make -f Makefile.cases bench   -> results/bench/bench.csv, scaling.csv, scaling.png
# bench.csv: for 1 and 2 threads, the 3D dam break of about 100 k particles, the 2D solitary
# case (Section 3, h = 0.01 m) and one house at the quick resolution (Section 6, h = 0.02 m):
# particles, neighbours per particle, steps, wall time, particle-steps per second, pair
# interactions per second, time per phase, peak memory, bytes per particle. Each run is the
# main phase only (no damping) for a short, fixed simulated time.
# A pair interaction is an ordered pair (i, j) of fluid particles within 2h in one step, so each
# pair counts twice (once for i, once for j); each is evaluated in two passes per step
# (XSPH + continuity, then momentum).
# scaling.csv/png: cost per particle-step, 1 thread, of the 3D dam break from about 25 k to 1 M
# particles (h from 0.0112 to 0.0033 m), 10 steps of a fixed dt each, the median of BENCH_REPEAT
# runs per size; the time stepping only (wall less output_s: the frame sphrun writes at t = 0
# took 25 % of a 10-step run at 25 k particles, a cost per run and not per step).
# The host first (host.txt, also at the top of summary.txt): the core's measured peak (core_peak.cpp:
# clock, FMA throughput per SIMD width, one thread's memory bandwidth), the CPU's model and which of sse4.2
# avx2 fma avx512f avx512vl it has, the SIMD path the runs take (sphrun --cpu-info), uptime and
# the thread counts. simd.csv: the 3D dam break on each SIMD path this CPU runs (sphrun --simd),
# 1 thread, alternated (simd_paths.sh). busy.csv: the 3D dam break beside a busy loop on one
# core, default thread count against -t 1 and -t 2 (busy_core.sh).
# The machine is shared: quote the median of BENCH_REPEAT runs (bench.csv has every run; the
# 1-thread, 2-thread and side-by-side runs alternate); the summary (summary.awk) prints the
# medians and the speed-up of 2 threads over 1, of the whole run and of the time stepping alone
# (wall less output_s: the frame writes are serial), then the time per step of each phase on 1
# and 2 threads.
# Threads "1+1": two 1-thread runs side by side (two rows per repeat). Their stepping time
# against one run alone is what the machine gives two busy cores at that moment (a busy
# second core, a lower clock with both cores loaded, shared cache and memory bandwidth): the
# ceiling of the 2-thread speed-up, printed next to it. It varied from x1.7 to x2.0 here.
# Threads "cpu0", "cpu1": the house case on one thread pinned to each core in turn (taskset;
# skipped without it or with one core). On a virtual machine the cores need not be equally fast
# (here one was 20-30 % slower than the other, alone, for a whole session): a 2-thread run
# balanced perfectly over them is then at most 1 + t_fast / t_slow times the fast core alone,
# which the summary prints.
BE           = $(RESULTS)/bench
BENCH_REPEAT ?= 3
BENCH_HEADER = case,threads,run,particles,fluid_particles,neighbours_per_particle,steps,wall_s,particle_steps_per_s,pair_interactions_per_s,neighbour_s,forces_s,integration_s,output_s,other_s,peak_rss_MB,bytes_per_particle
SCALE_H      = 0.0112 0.0072 0.004536 0.00334
# simulated time of each case's runs (the pinned house runs use the house's), main phase only
BENCH_END    = dambreak3d:0.01 solitary2d:0.2 house:0.05
BENCH_RUN    = --set damping.enabled=false --set output.interval=1
# simulated time of the SIMD-path and busy-core runs of the 3D dam break
BENCH_SIMD_END = 0.005
BENCH_BUSY_END = 0.02
.PHONY: bench bench-peer
# Side by side with a peer code (peer.sh; ../shared/peer/README.md says how to build one under
# /tmp): PEER is a command that runs the peer once at h = dp = its argument and prints one CSV
# line (peer.sh's header says which); results/bench/peer/peer.csv and summary.txt.
PEER_H ?= 0.0112 0.0072 0.004536

bench: build
	@mkdir -p $(BE)
	@{ $(BIN)/sphrun --cpu-info | sed 's/^/host: /'; echo "host: uptime: $$(uptime)"; \
	  echo "host: $$(nproc) cores; runs at -t 1, -t 2, two -t 1 side by side, and the default (chosen by timing)"; } | tee $(BE)/host.txt
	@$(CXX) -O2 -std=c++20 -o $(BE)/core_peak pipelines/bench/core_peak.cpp && $(BE)/core_peak | sed 's/^/host: core peak: /' | tee -a $(BE)/host.txt
	$(BIN)/sphgeom pipelines/bench/dambreak3d.toml -o $(BE)/dambreak3d.h5 > /dev/null
	$(BIN)/sphgeom pipelines/solitary/solitary.toml -o $(BE)/solitary2d.h5 --set resolution.h=0.01 > /dev/null
	$(BIN)/sphgeom pipelines/houses/houses.toml -o $(BE)/house.h5 --set resolution.h=0.02 \
	  --set mesh.file=\"../../meshes/house_traditional.obj\" > /dev/null
	@echo "$(BENCH_HEADER)" > $(BE)/bench.csv
	@for c in $(BENCH_END); do \
	  n=$${c%%:*}; e=$${c##*:}; run="--set time.end=$$e $(BENCH_RUN)"; \
	  for k in $$(seq $(BENCH_REPEAT)); do \
	    for t in 1 2; do \
	      $(BIN)/sphrun $(BE)/$$n.h5 -o $(BE)/run_$$n -q -t $$t $$run || exit 1; \
	      echo "$$n,$$t,$$k,$$(tail -1 $(BE)/run_$$n/perf.csv | cut -d, -f2-)" >> $(BE)/bench.csv; \
	    done; \
	    $(BIN)/sphrun $(BE)/$$n.h5 -o $(BE)/run_$${n}_a -q -t 1 $$run & \
	    $(BIN)/sphrun $(BE)/$$n.h5 -o $(BE)/run_$${n}_b -q -t 1 $$run || exit 1; wait $$! || exit 1; \
	    for r in a b; do echo "$$n,1+1,$$k,$$(tail -1 $(BE)/run_$${n}_$$r/perf.csv | cut -d, -f2-)" >> $(BE)/bench.csv; done; \
	  done; \
	done
	@if command -v taskset > /dev/null && [ "$$(nproc)" -ge 2 ]; then \
	  run="--set time.end=$(patsubst house:%,%,$(filter house:%,$(BENCH_END))) $(BENCH_RUN)"; \
	  for k in $$(seq $(BENCH_REPEAT)); do \
	    for c in 0 1; do \
	      taskset -c $$c $(BIN)/sphrun $(BE)/house.h5 -o $(BE)/run_house -q -t 1 $$run || exit 1; \
	      echo "house,cpu$$c,$$k,$$(tail -1 $(BE)/run_house/perf.csv | cut -d, -f2-)" >> $(BE)/bench.csv; \
	    done; \
	  done; \
	fi
	@echo "case,particles,h_m,ns_per_particle_step,pair_interactions_per_s,bytes_per_particle,peak_rss_MB" > $(BE)/scaling.csv
	@for h in $(SCALE_H); do \
	  $(BIN)/sphgeom pipelines/bench/dambreak3d.toml -o $(BE)/scale.h5 --set resolution.h=$$h > /dev/null || exit 1; \
	  dt=$$(awk -v h=$$h 'BEGIN{printf "%.6g", 0.2 * h / 20}'); \
	  rm -f $(BE)/scale_runs.csv; \
	  for k in $$(seq $(BENCH_REPEAT)); do \
	    $(BIN)/sphrun $(BE)/scale.h5 -o $(BE)/run_scale -q -t 1 --set time.dt=$$dt \
	      --set time.end=$$(awk -v d=$$dt 'BEGIN{printf "%.6g", 10 * d}') $(BENCH_RUN) || exit 1; \
	    sed -n 2p $(BE)/run_scale/perf.csv >> $(BE)/scale_runs.csv; \
	  done; \
	  awk -F, '{s = $$6 - $$12; printf "%.6g,%s\n", 1e9 * s / ($$2 * $$5), $$0}' $(BE)/scale_runs.csv | sort -t, -k1 -g | \
	    sed -n "$$(( ($(BENCH_REPEAT) + 1) / 2 ))p" | \
	    awk -F, -v h=$$h '{printf "dambreak3d,%s,%s,%.1f,%.4g,%s,%s\n", $$3, h, $$1, $$9 * $$7 / ($$7 - $$13), $$16, $$15}' >> $(BE)/scaling.csv; \
	done
	@rm -f $(BE)/scale.h5 $(BE)/scale_runs.csv
	-gnuplot -e "in='$(BE)/scaling.csv'; out='$(BE)/scaling.png'" pipelines/bench/scaling.gp
	@bash pipelines/bench/simd_paths.sh $(BIN) $(BE)/dambreak3d.h5 $(BE) $(BENCH_REPEAT) \
	  --set time.end=$(BENCH_SIMD_END) $(BENCH_RUN) > $(BE)/simd.txt
	@bash pipelines/bench/busy_core.sh $(BIN) $(BE)/dambreak3d.h5 $(BE) $(BENCH_REPEAT) \
	  --set time.end=$(BENCH_BUSY_END) $(BENCH_RUN) > $(BE)/busy.txt
	@{ cat $(BE)/host.txt; echo "host: uptime at the end: $$(uptime)"; \
	  echo "pair interactions: ordered pairs (i, j) within 2h per step, so each pair counts twice"; \
	  awk -f pipelines/bench/summary.awk $(BE)/bench.csv; column -s, -t $(BE)/scaling.csv; \
	  echo "SIMD paths, 3D dam break, 1 thread (simd.csv):"; cat $(BE)/simd.txt; \
	  echo "beside a busy loop on one core, 3D dam break (busy.csv):"; cat $(BE)/busy.txt; } | tee $(BE)/summary.txt

bench-peer: build
	@test -n "$(PEER)" || { echo "bench-peer: set PEER, a command that runs the peer at one h (pipelines/bench/peer.sh)"; exit 2; }
	BIN=$(BIN) bash pipelines/bench/peer.sh $(BE)/peer "$(PEER)" $(PEER_H)
	awk -F, -f pipelines/bench/peer_summary.awk $(BE)/peer/peer.csv | tee $(BE)/peer/summary.txt
