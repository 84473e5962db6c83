# Section 6: solitary-wave impact on the three house designs (the main job).
#   make -f Makefile.cases -j3 houses        quick: the wave in 2D (h = 0.0035 m), the houses in 3D at
#                                            h = 0.01 m on half the flume, cut at x = 2.85 m, the house's
#                                            particles set dx/2 into it (8 min 19 s on 2 cores;
#                                            pipelines/houses/README.md)
#   make -f Makefile.cases -j3 houses RES=fine   the same with the houses at h = 0.0075 m (about 20 min)
#   make -f Makefile.cases houses RES=paper  the paper's setup: 3D falling block, whole flume, h = 0.01 m
#   WAVE=block, SYM=full, HOUSE_H=...        the 3D block, the whole flume, another h at any RES
# The three designs are independent targets (houses-traditional, houses-original,
# houses-modified): `make -j3` runs them side by side, after the 2D wave (WAVE=2d).
HO        = $(RESULTS)/houses
RES      ?= quick
HOUSE_H_quick = 0.01
HOUSE_H_fine  = 0.0075
HOUSE_H_paper = 0.01
HOUSE_H  ?= $(HOUSE_H_$(RES))
# HOUSE_INSET: the house's boundary particles set that fraction of dx into its solid ([mesh] inset),
# so that the fluid, held r0 = dx from them, fills up to the surface and the doors and gaps keep
# their width (pipelines/houses/README.md, "The inset"); RES=paper keeps the paper's particles on
# the surface (0)
HOUSE_INSET_quick = 0.5
HOUSE_INSET_fine  = 0.5
HOUSE_INSET_paper = 0
HOUSE_INSET ?= $(HOUSE_INSET_$(RES))
# SYM=half: half the flume about its centreline y = 0.2, with mirror ghosts ([domain] symmetry_axis;
# the scene is symmetric); SYM=full: the whole flume, as the paper (the default of RES=paper).
SYM_quick = half
SYM_fine  = half
SYM_paper = full
SYM      ?= $(SYM_$(RES))
SYM_SET_half = --set domain.symmetry_axis=\"y\" --set domain.symmetry_at=0.2
SYM_SET_full =
# WAVE=2d (the default of RES=quick): the wave the falling block makes is computed in 2D
# (house2d.toml, the flume's x-z plane, upstream of the house laterally uniform) at WAVE2D_H, and its
# state at t = NEST_T nested into the 3D scene (nest_sets.sh: [[fluid]] wave = "from_frame", the
# block following the 2D block's path); WAVE=block (the default of RES=paper): the paper's 3D falling
# block. pipelines/houses/README.md has the measurements behind the choice.
WAVE_quick = 2d
WAVE_fine  = 2d
WAVE_paper = block
WAVE     ?= $(WAVE_$(RES))
WAVE2D_H ?= 0.0035
# the 2D state nested at NEST_T = 1.0 s (0.15 s before the water reaches the house) with the 3D flume
# cut at CUT_X = 2.85 m, where the 2D flow is then at rest (mean speed 0.005 m/s): the water behind
# the wave and the block are left out (pipelines/houses/README.md, "The cut"); CUT_X= keeps the
# whole flume and the block, nested at NEST_T
NEST_T   ?= 1.0
CUT_X    ?= 2.85
HOUSE_END = 2.2
WAVE_DEP_2d    = $(HO)/wave2d/done
WAVE_DEP_block =
DESIGNS   = traditional original modified
HOUSE_THREADS ?= 1
# the 3D runs' time scheme (time.scheme): leapfrog, the paper's; verlet, one pair pass per step
# (measured at h = 0.01: x1.33 faster, loads within the members' scatter: pipelines/houses/README.md)
HOUSE_SCHEME ?= leapfrog
ENSEMBLE_N ?= 4
# ParaView opens each run's own frames: <design>/run/frames/series.xdmf (no VTU copy; `sphpost vtk
# RUN -o DIR` still writes one on demand).
.PHONY: houses houses-ensemble $(addprefix houses-,$(DESIGNS))
.PRECIOUS: $(HO)/%/done

# the 2D wave (WAVE=2d), to NEST_T (with CUT_X= the 3D block is held at 2h or more and follows the
# 2D block's path from NEST_T: nest_sets.sh); the designs wait for it, so it takes the threads sphrun
# chooses (both cores when they are free)
WAVE2D_END ?= $(NEST_T)
$(HO)/wave2d/done: pipelines/houses/house2d.toml | build
	@mkdir -p $(@D)
	$(BIN)/sphgeom $< -o $(@D)/case.h5 --set resolution.h=$(WAVE2D_H) --set time.end=$(WAVE2D_END) > $(@D)/sphgeom.txt
	$(SPHRUN_MPI) $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run $(if $(SPHRUN_MPI),-t 1)
	@touch $@

$(HO)/%/done: pipelines/houses/houses.toml meshes/house_%.obj $(WAVE_DEP_$(WAVE)) | build
	@test -n "$(HOUSE_H)" || { echo "RES must be quick, fine or paper"; exit 2; }
	@case "$(SYM)" in half|full) ;; *) echo "SYM must be half or full"; exit 2;; esac
	@case "$(WAVE)" in 2d|block) ;; *) echo "WAVE must be 2d or block"; exit 2;; esac
	@mkdir -p $(@D)
	nest=$$(if [ "$(WAVE)" = 2d ]; then bash pipelines/houses/nest_sets.sh $(HO)/wave2d/run $(NEST_T) $(HOUSE_END) $(@D)/block_path.csv $(HOUSE_H) $(CUT_X); fi) || exit 2; \
	$(BIN)/sphgeom $< -o $(@D)/case.h5 --set mesh.file=\"../../meshes/house_$*.obj\" --set resolution.h=$(HOUSE_H) \
	  --set mesh.inset=$(HOUSE_INSET) $(SYM_SET_$(SYM)) $$nest --preview $(@D)/preview.vtu > $(@D)/sphgeom.txt 2> $(@D)/sphgeom.err; s=$$?; cat $(@D)/sphgeom.err >&2; exit $$s
	$(SPHRUN_MPI) $(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -t $(HOUSE_THREADS) --set time.scheme=\"$(HOUSE_SCHEME)\"
	@touch $@

$(addprefix houses-,$(DESIGNS)): houses-%: $(HO)/%/done

houses: $(foreach d,$(DESIGNS),$(HO)/$(d)/done)
	bash pipelines/houses/report.sh $(HO) $(BIN) "$(DESIGNS)" $(HOUSE_H) $(HOUSE_INSET)
	@cat $(HO)/report.md

# The scatter of the peaks under round-off-level perturbations (pipelines/houses/ensemble.sh):
# ENSEMBLE_N runs per design, two side by side; RESULTS/houses/ensemble/ensemble.md.
# Quick resolution: 4 runs x 3 designs x about 80 s of one core, so about 8 min with -j2's 2 cores.
houses-ensemble: $(foreach d,$(DESIGNS),$(HO)/$(d)/done)
	bash pipelines/houses/ensemble.sh $(HO) $(BIN) "$(DESIGNS)" $(ENSEMBLE_N) 2
	bash pipelines/houses/report.sh $(HO) $(BIN) "$(DESIGNS)" $(HOUSE_H) $(HOUSE_INSET)

# The convergence study of the loads (issue 21; pipelines/houses/study.sh, study_summary.sh): the
# three designs at each h of HOUSE_STUDY_H (an entry h:M gives that h M members instead of
# HOUSE_STUDY_M) for each house inset of HOUSE_STUDY_INSET (0, the reference: the paper's particles
# on the surface), nested from the default 2D wave, half flume, one thread per run, two side by side;
# results/houses/study/study.csv and study.md (converged values, bands, the h for 10 % and 5 %, and
# every configuration against them). The measured study.csv is kept in pipelines/houses/ (report.md's
# bands come from it). Cost of the default lists on the 2-core machine here: about 5 hours (inset 0:
# 21,000 s of CPU; inset 0.5 about as much, from the CPU per run of pipelines/houses/study.md).
HOUSE_STUDY_H ?= 0.015 0.01 0.0075 0.005:1
HOUSE_STUDY_M ?= 3
HOUSE_STUDY_INSET ?= 0 0.5
.PHONY: houses-study
houses-study: $(HO)/wave2d/done
	@command -v /usr/bin/time > /dev/null || bash scripts/install-deps.sh
	sets=$$(bash pipelines/houses/nest_sets.sh $(HO)/wave2d/run $(NEST_T) $(HOUSE_END) $(HO)/study_block_path.csv 0.01 $(CUT_X)) || exit 2; \
	for i in $(HOUSE_STUDY_INSET); do \
	  bash pipelines/houses/study.sh $(HO)/study/inset_$$i $(BIN) "$(DESIGNS)" "$(HOUSE_STUDY_H)" $(HOUSE_STUDY_M) 2 -- \
	    $(SYM_SET_half) $$sets --set mesh.inset=$$i > /dev/null || exit 2; done; \
	awk 'FNR > 1 || NR == 1' $(foreach i,$(HOUSE_STUDY_INSET),$(HO)/study/inset_$(i)/study.csv) > $(HO)/study/study.csv
	bash pipelines/houses/study_summary.sh $(HO)/study/study.csv > $(HO)/study/study.md
	@cat $(HO)/study/study.md
