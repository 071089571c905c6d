# A two-layer library in which the lower layer includes a header of the higher one:
# scripts/check_layers.py must reject it (ctest: layers_rejects_upward_include).
plenoscene_layer(low)
plenoscene_layer(high LAYERS low)
