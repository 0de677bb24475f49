# The simulator: one static library and the veridem command.

# version.cpp names the commit of the tree being built, so it is written at
# build time, every build (cmake/write_version.cmake).
add_custom_target(veridem_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/veridem/version.cpp.in
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/version.cpp -DPROJECT_VERSION=${PROJECT_VERSION}
          -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID} -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  VERBATIM)

add_library(veridem_core STATIC
  veridem/precision.cpp
  veridem/contact/law_registry.cpp
  veridem/scene/load_scene.cpp
  veridem/scene/nearest_name.cpp
  veridem/io/h5_file.cpp
  veridem/io/contained_read.cpp
  veridem/protocol/progress.cpp
  veridem/protocol/run_scene.cpp
  veridem/protocol/run_inputs.cpp
  veridem/app/collide.cpp
  veridem/app/measure.cpp
  veridem/export/lammps_deck.cpp
  veridem/app/run_float.cpp
  veridem/app/run_double.cpp
  veridem/app/run_long_double.cpp
  veridem/app/run_float128.cpp
  veridem/app/run_bin50.cpp
  veridem/app/model_free_float.cpp
  veridem/app/model_free_double.cpp
  veridem/app/model_free_long_double.cpp
  veridem/app/model_free_float128.cpp
  veridem/app/model_free_bin50.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_dependencies(veridem_core veridem_version)
target_include_directories(veridem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(veridem_core PUBLIC veridem_flags Eigen3::Eigen Boost::headers HDF5::HDF5
                      tomlplusplus::tomlplusplus veridem_cholmod quadmath)  # quadmath: float128, ships with GCC
veridem_precompile(veridem_core NUMERIC)

# The generator of the golden datasets (docs/golden-format.md): builds cases
# with the simulator and the independent references, writes golden/.
add_library(veridem_golden_generator STATIC
  veridem/golden/families.cpp
  veridem/golden/collisions.cpp
  veridem/golden/collision_specs.cpp
  veridem/golden/event_collisions.cpp
  veridem/golden/packings.cpp
  veridem/golden/lattices.cpp
  veridem/golden/energy.cpp
  veridem/golden/moduli.cpp
  veridem/golden/protocol.cpp
  veridem/golden/prepared_state.cpp
  veridem/golden/scene_text.cpp
  veridem/golden/golden_file.cpp
  veridem/golden/manifest.cpp
  veridem/golden/generate.cpp)
target_link_libraries(veridem_golden_generator PUBLIC veridem_core veridem_reference OpenSSL::Crypto)
veridem_precompile(veridem_golden_generator NUMERIC)
# Two unity units (docs/building.md, "Unity builds"): the three collision
# files, which share the collision code in five precisions, and the other
# families with what they share (each family keeps its Spec, specs() and
# make_case() in a namespace of its own).  The writer, the manifest and the
# driver compile per file.
set_target_properties(veridem_golden_generator PROPERTIES UNITY_BUILD ${VERIDEM_UNITY_BUILD} UNITY_BUILD_MODE GROUP)
set_source_files_properties(veridem/golden/collisions.cpp veridem/golden/collision_specs.cpp
                            veridem/golden/event_collisions.cpp PROPERTIES UNITY_GROUP collisions)
set_source_files_properties(veridem/golden/packings.cpp veridem/golden/lattices.cpp veridem/golden/energy.cpp
                            veridem/golden/moduli.cpp veridem/golden/protocol.cpp veridem/golden/prepared_state.cpp
                            veridem/golden/scene_text.cpp PROPERTIES UNITY_GROUP families)

# veridem reproduce carries its scenes (scenes/reproduce/<scale>/*.toml) compiled in,
# and finds its plotting script next to itself.
set(reproduction_scene_dir ${PROJECT_SOURCE_DIR}/scenes/reproduce)
file(GLOB_RECURSE reproduction_scene_files CONFIGURE_DEPENDS ${reproduction_scene_dir}/*.toml)
set(reproduction_scenes_cpp ${CMAKE_CURRENT_BINARY_DIR}/reproduction_scenes.cpp)
add_custom_command(OUTPUT ${reproduction_scenes_cpp}
  COMMAND ${CMAKE_COMMAND} -DSCENES=${reproduction_scene_dir} -DOUTPUT=${reproduction_scenes_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_reproduction_scenes.cmake
  DEPENDS ${reproduction_scene_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_reproduction_scenes.cmake
  COMMENT "Embedding scenes/reproduce")
set(plot_reproduction ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/plot-reproduction)
add_custom_command(OUTPUT ${plot_reproduction}
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/scripts/plot-reproduction ${plot_reproduction}
  DEPENDS ${PROJECT_SOURCE_DIR}/scripts/plot-reproduction)
add_custom_target(plot_reproduction_script DEPENDS ${plot_reproduction})

add_executable(veridem veridem/cli/main.cpp veridem/cli/run_command.cpp veridem/cli/collide_command.cpp
                       veridem/cli/moduli_command.cpp
                       veridem/cli/golden_command.cpp
                       veridem/cli/reproduce_command.cpp veridem/cli/reproduction_folder.cpp
                       veridem/cli/child_jobs.cpp ${reproduction_scenes_cpp})
add_dependencies(veridem plot_reproduction_script)
target_link_libraries(veridem PRIVATE veridem_core veridem_reference veridem_golden_generator CLI11::CLI11)
target_sources(veridem PRIVATE veridem/cli/check_command.cpp)  # veridem check: golden/cpp's checker
target_sources(veridem PRIVATE veridem/cli/export_command.cpp)  # veridem export lammps
target_link_libraries(veridem PRIVATE veridem_golden::veridem_golden)
veridem_precompile(veridem NUMERIC)
# One translation unit (docs/building.md, "Unity builds"): the commands share
# one parse of the headers and one copy of the templates they instantiate.
set_target_properties(veridem PROPERTIES UNITY_BUILD ${VERIDEM_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 0)
