# asa11_geo_single's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa11 (section 1.6) reads every *GEOMOBJECT: the torus, a second lesson model.
add_snapshot(${STEP} torus ${ASE_MODELS_DIR}/asa00_torus.ASE)
