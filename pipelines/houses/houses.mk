# Section 6: solitary-wave impact on the three house designs (the main job).
#   make -f Makefile.cases houses            quick resolution (h = 0.02 m)
#   make -f Makefile.cases houses RES=paper  the paper's h = 0.01 m and whole flume
#   make -f Makefile.cases houses SYM=full   the whole flume at the quick h (default: half, SYM=half)
# The three designs are independent targets (houses-traditional, houses-original,
# houses-modified): `make -j3` runs them side by side.
# Measured on 2 shared cores: quick resolution, all three designs with -j2, 3 min (about 90 s of
# sphrun per design: 24.9 k particles, 4020 damping + 9800 steps); with the half flume (SYM=half,
# 12.8 k particles), `make -j3 houses` 1 min 46 s after the build (session 11, load about 3).
HO        = $(RESULTS)/houses
RES      ?= quick
HOUSE_H_quick = 0.02
HOUSE_H_paper = 0.01
HOUSE_H   = $(HOUSE_H_$(RES))
# SYM=half: half the flume about its centreline y = 0.2, with mirror ghosts ([domain] symmetry_axis;
# the scene is symmetric); SYM=full: the whole flume, as the paper (the default of RES=paper).
SYM_quick = half
SYM_paper = full
SYM      ?= $(SYM_$(RES))
SYM_SET_half = --set domain.symmetry_axis=\"y\" --set domain.symmetry_at=0.2
SYM_SET_full =
DESIGNS   = traditional original modified
HOUSE_THREADS ?= 1
ENSEMBLE_N ?= 4
# ParaView opens each run's own frames: <design>/run/frames/series.xdmf (no VTU copy; `sphpost vtk
# RUN -o DIR` still writes one on demand).
.PHONY: houses houses-ensemble $(addprefix houses-,$(DESIGNS))
.PRECIOUS: $(HO)/%/done

$(HO)/%/done: pipelines/houses/houses.toml meshes/house_%.obj | build
	@test -n "$(HOUSE_H)" || { echo "RES must be quick or paper"; exit 2; }
	@case "$(SYM)" in half|full) ;; *) echo "SYM must be half or full"; exit 2;; esac
	@mkdir -p $(@D)
	$(BIN)/sphgeom $< -o $(@D)/case.h5 --set mesh.file=\"../../meshes/house_$*.obj\" --set resolution.h=$(HOUSE_H) \
	  $(SYM_SET_$(SYM)) --preview $(@D)/preview.vtu > $(@D)/sphgeom.txt 2> $(@D)/sphgeom.err; s=$$?; cat $(@D)/sphgeom.err >&2; exit $$s
	$(BIN)/sphrun $(@D)/case.h5 -o $(@D)/run -t $(HOUSE_THREADS)
	@touch $@

$(addprefix houses-,$(DESIGNS)): houses-%: $(HO)/%/done

houses: $(foreach d,$(DESIGNS),$(HO)/$(d)/done)
	bash pipelines/houses/report.sh $(HO) $(BIN) "$(DESIGNS)" $(HOUSE_H)
	@cat $(HO)/report.md

# The scatter of the peaks under round-off-level perturbations (pipelines/houses/ensemble.sh):
# ENSEMBLE_N runs per design, two side by side; RESULTS/houses/ensemble/ensemble.md.
# Quick resolution: 4 runs x 3 designs x about 80 s of one core, so about 8 min with -j2's 2 cores.
houses-ensemble: $(foreach d,$(DESIGNS),$(HO)/$(d)/done)
	bash pipelines/houses/ensemble.sh $(HO) $(BIN) "$(DESIGNS)" $(ENSEMBLE_N) 2
	bash pipelines/houses/report.sh $(HO) $(BIN) "$(DESIGNS)" $(HOUSE_H)
