# FindOSMesa: Mesa's off-screen rendering library (Debian libosmesa6-dev), through its
# pkg-config file. Defines the imported target PkgConfig::OSMESA and OSMesa_FOUND, OSMesa_VERSION.
# Used by the project's own build and by the installed stringnetConfig.cmake.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
set(OSMesa_VERSION "${OSMESA_VERSION}")
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OSMesa REQUIRED_VARS OSMESA_LINK_LIBRARIES
                                  VERSION_VAR OSMesa_VERSION)
