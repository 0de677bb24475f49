# veridem_golden: the header-only C++ reader and checker of golden datasets
# (docs/golden-format.md).  Installs as the CMake package veridem_golden
# (component veridem_golden):
#   find_package(veridem_golden REQUIRED)
#   target_link_libraries(app PRIVATE veridem_golden::veridem_golden)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(veridem_golden INTERFACE)
add_library(veridem_golden::veridem_golden ALIAS veridem_golden)
target_include_directories(veridem_golden INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(veridem_golden INTERFACE cxx_std_20)
target_link_libraries(veridem_golden INTERFACE HDF5::HDF5)

set(VERIDEM_GOLDEN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/veridem_golden)
install(TARGETS veridem_golden EXPORT veridem_golden_targets COMPONENT veridem_golden)
install(DIRECTORY include/veridem_golden DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT veridem_golden)
install(EXPORT veridem_golden_targets NAMESPACE veridem_golden:: DESTINATION ${VERIDEM_GOLDEN_CMAKE_DIR}
        COMPONENT veridem_golden)
configure_package_config_file(cmake/veridem_goldenConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/veridem_goldenConfig.cmake
                              INSTALL_DESTINATION ${VERIDEM_GOLDEN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/veridem_goldenConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veridem_goldenConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/veridem_goldenConfigVersion.cmake
        DESTINATION ${VERIDEM_GOLDEN_CMAKE_DIR} COMPONENT veridem_golden)
