# Install layout, mirrored by the build tree: libraries in <build>/<libdir> and the shipped
# config reachable as <build>/<datadir>/icosa/config, so a library finds the presets the same
# way built and installed (config_directory.hpp), with no absolute path compiled in.
include(GNUInstallDirs)
set(ICOSA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/icosa)
set(ICOSA_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/icosa)
# Only their relative position matters (for the compiled-in relative path).
set(ICOSA_INSTALL_LIBDIR_ABS /prefix/${CMAKE_INSTALL_LIBDIR})
set(ICOSA_INSTALL_CONFIGDIR_ABS /prefix/${ICOSA_INSTALL_DATADIR}/config)

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${ICOSA_INSTALL_DATADIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/config ${CMAKE_BINARY_DIR}/${ICOSA_INSTALL_DATADIR}/config
     SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/idl ${CMAKE_BINARY_DIR}/${ICOSA_INSTALL_DATADIR}/idl
     SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/components/viewer/web
     ${CMAKE_BINARY_DIR}/${ICOSA_INSTALL_DATADIR}/viewer SYMBOLIC)

# Installed programs and libraries find icosa's libraries beside them, wherever the prefix is.
file(RELATIVE_PATH bindir_to_libdir /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${bindir_to_libdir};$ORIGIN")
