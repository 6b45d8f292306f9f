# asa01_text_read's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# Section 1.1: the last line is read once, and a lone "}" is a line (the original's
# feof loop reads the last line twice, its iLen < 3 test drops the "}" lines).
add_snapshot(${STEP} no_final_newline ${CMAKE_SOURCE_DIR}/tests/data/pyramid_no_final_newline.ASE)
