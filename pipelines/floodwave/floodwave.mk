# --- Section 5: flood wave on a square column (Yeh & Petroff; Figs. 5-6) ----------------------
# FW_H: smoothing length; presets 0.005 (the paper), 0.01, 0.02 (the quick default). At 0.02 m
# the lattice holds no wet-bed layer thinner than one spacing: the wet bed is one layer, 0.02 m.
# FW_END: simulated time after the gate opens. REF: the digitised data (relative to the
# repository root; CI has shared/ beside the clone). Writes results/floodwave/ (h_<FW_H>/):
# force_sim.csv, velocity_sim_{paper,pysph}.csv, the binned data, errors.csv, time_shift.txt,
# fig6.png, fig5_t*.png.
FW      = $(RESULTS)/floodwave
FW_H   ?= 0.02
FW_END ?= 2.0
REF    ?= ../shared/reference/yeh-petroff
# FW_BOUNDARY: repulsive (eq. 6, the paper) or dummy (Adami et al.; its rows of wall particles
# cropped to the flume up to z = 0.8 m, above the highest water, instead of filling the domain)
FW_BOUNDARY ?= repulsive
FW_SET_repulsive =
FW_SET_dummy = --set physics.boundary=\"dummy\" --set 'domain.crop_min=[-0.03, -0.03, -0.03]' \
  --set 'domain.crop_max=[1.63, 0.64, 0.8]'
FW_DIR  = $(FW)/h_$(FW_H)$(if $(filter dummy,$(FW_BOUNDARY)),_dummy)
FW_BED_COARSE = --set 'fluid[1].max=[1.6, 0.61, 0.02]'
FW_BED  = $(if $(filter 0.02,$(FW_H)),$(FW_BED_COARSE))
FW_SNAP = 0.3 0.6 0.9 1.2
.PHONY: floodwave

floodwave: build
	@case "$(FW_BOUNDARY)" in repulsive|dummy) ;; *) echo "FW_BOUNDARY must be repulsive or dummy"; exit 2;; esac
	@mkdir -p $(FW_DIR)
	$(BIN)/sphgeom pipelines/floodwave/floodwave.toml -o $(FW_DIR)/case.h5 --set resolution.h=$(FW_H) $(FW_BED) \
	  $(FW_SET_$(FW_BOUNDARY)) > $(FW_DIR)/sphgeom.txt
	$(BIN)/sphrun $(FW_DIR)/case.h5 -o $(FW_DIR)/run -q $(SPHRUN_T) --set time.end=$(FW_END)
	$(BIN)/sphpost monitors $(FW_DIR)/run
	bash pipelines/floodwave/compare.sh $(FW_DIR)/run $(REF) $(FW_DIR)
	gnuplot -e "dir='$(FW_DIR)'; ref='$(REF)'; h='$(FW_H)'; fs='$$(grep -o 'force [-0-9.na]*' $(FW_DIR)/time_shift.txt | cut -d' ' -f2)'; vs='$$(grep -o 'velocity [-0-9.na]*' $(FW_DIR)/time_shift.txt | cut -d' ' -f2)'" \
	  pipelines/floodwave/fig6.gp
	@for t in $(FW_SNAP); do \
	  f=$$(awk -v t=$$t 'BEGIN{printf "%06d", t / 0.05 + 0.5}'); \
	  [ -f $(FW_DIR)/run/frames/frame_$$f.h5 ] || continue; \
	  $(BIN)/sphpost csv $(FW_DIR)/run/frames/frame_$$f.h5 -o $(FW_DIR)/fig5.csv; \
	  gnuplot -e "in='$(FW_DIR)/fig5.csv'; out='$(FW_DIR)/fig5_t$$t.png'; ttl='t = $$t s (simulation time), h = $(FW_H) m'" \
	    pipelines/floodwave/snapshot.gp; \
	done; rm -f $(FW_DIR)/fig5.csv
	@cp $(FW_DIR)/errors.csv $(FW_DIR)/time_shift.txt $(FW_DIR)/fig6.png $(FW)/
	@echo "floodwave (h = $(FW_H) m): $(FW_DIR)/fig6.png, fig5_t*.png, errors.csv"; grep -E '^(done|bench):' $(FW_DIR)/run/run.log
