# asa06_object's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa06 (section 1.5) moves the code behind an interface; the picture must not change.
add_same_picture(${STEP} ${PREVIOUS_STEP} default)
