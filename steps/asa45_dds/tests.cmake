# asa45_dds's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).
#
# The step draws asa36's crowd as before.
add_same_picture(${STEP} asa36_instance crowd25_time0.5 --instances 25 --time 0.5)
