# --- Speed against accuracy (issue 8): convergence and option study -------------------------
#   make -f Makefile.cases -j2 convergence               the full study (1,520 s of CPU, ~15 min
#                                                        on 2 free cores; the finest 2D h is 0.005)
#   make -f Makefile.cases -j2 convergence CONV_QUICK=1  coarse resolutions only (minutes)
# Every run is a target of its own (results/convergence/runs/NAME/row.csv, made by run_case.sh:
# sphgeom with its estimate, sphrun under /usr/bin/time -v, sphpost wave/block/surface or the
# force monitors), so `make -j` runs them side by side, one thread each. Then summarize.sh writes
# results/convergence/table.csv (one row per run), richardson.csv (observed order, extrapolated
# value and its uncertainty for A/d and the front-wall peak), pareto.png and summary.md.
# NAME = <case>_<variant>_h<h> (run_case.sh lists the cases and variants).
CV          = $(RESULTS)/convergence
CONV_QUICK ?=
CONV_THREADS ?= 1                             # threads per run (runs go side by side under make -j)
ifeq ($(CONV_QUICK),)
CONV_SOL_H   = 0.02 0.015 0.01 0.0075 0.005   # 2D solitary series (the paper: 0.01)
CONV_HOUSE_H = 0.03 0.02 0.015               # house (traditional design) series (h = 0.01: houses RES=paper)
CONV_VAR_H   = 0.01                           # the option variants of the 2D solitary case
CONV_3D_H    = 0.02                           # 2D against 3D (solitary)
CONV_HVAR_H  = 0.02                           # delta-SPH on the house (force noise)
CONV_HSYM_H  = 0.02 0.015 0.01 0.0075         # house, half the flume (symmetry plane): half the cost
else
CONV_SOL_H   = 0.04 0.03 0.02
CONV_HOUSE_H = 0.05 0.04 0.03
CONV_VAR_H   = 0.03
CONV_3D_H    = 0.04
CONV_HVAR_H  = 0.05
CONV_HSYM_H  = 0.05 0.04 0.03
endif
CONV_VARIANTS = hdx1.3 wendland cfl0.125 cfl0.5 particles delta0.1 analytic
# the 2D solitary series with both boundary models (dummy: pipelines/boundary/README.md)
CONV_RUNS = $(foreach h,$(CONV_SOL_H),sol2d_base_h$(h) sol2d_dummy_h$(h)) \
            $(foreach v,$(CONV_VARIANTS),sol2d_$(v)_h$(CONV_VAR_H)) \
            $(foreach h,$(CONV_3D_H),sol3d_base_h$(h) $(if $(filter $(h),$(CONV_SOL_H)),,sol2d_base_h$(h))) \
            $(foreach h,$(CONV_HOUSE_H),house_base_h$(h)) \
            $(foreach h,$(CONV_HSYM_H),house_sym_h$(h)) \
            house_delta0.1_h$(CONV_HVAR_H)
CONV_ROWS = $(foreach r,$(sort $(CONV_RUNS)),$(CV)/runs/$(r)/row.csv)
.PHONY: convergence
.PRECIOUS: $(CV)/runs/%/row.csv

$(CV)/runs/%/row.csv: pipelines/convergence/run_case.sh pipelines/solitary/solitary.toml \
    pipelines/convergence/solitary3d.toml pipelines/houses/houses.toml | build
	@command -v /usr/bin/time > /dev/null || bash scripts/install-deps.sh
	bash pipelines/convergence/run_case.sh $* $(@D) $(BIN) $(CONV_THREADS)

convergence: $(CONV_ROWS)
	bash pipelines/convergence/summarize.sh $(CV) $(CONV_ROWS)
	@cat $(CV)/summary.md

# Savings of modelling only what a scene requires (shortened or cropped tank, analytic walls,
# 2D): results/convergence/savings.md (particles and wall time per step at h = CONV_SAVINGS_H).
CONV_SAVINGS_H ?= 0.02
.PHONY: convergence-savings
convergence-savings: | build
	bash pipelines/convergence/savings.sh $(CV) $(BIN) $(CONV_SAVINGS_H)
