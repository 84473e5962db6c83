# --- boundary models side by side (pipelines/boundary/README.md) -------------------------------
# The paper's repulsive force (eq. 6) against dummy wall particles (Adami et al. 2012) on still
# water, the dam break, the 2D solitary wave at h = 0.02, 0.015, 0.01 and the flood wave at
# h = 0.02: results/boundary/table.md. About 10 min of CPU on one core.
BM = $(RESULTS)/boundary
.PHONY: boundary-models
boundary-models: build
	bash pipelines/boundary/compare.sh $(BUILD) $(BM) $(REF)
