# asa45: the DDS decoder, Debian's libsquish (pkg-config libsquish), for this step and the ones after it.
pkg_check_modules(SQUISH REQUIRED libsquish)
target_link_libraries(${name}_lesson PUBLIC ${SQUISH_LINK_LIBRARIES})
