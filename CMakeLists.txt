cmake_minimum_required(VERSION 3.22)
project(facet VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FACET_BUILD_TESTS "Build the tests (needs GoogleTest and Mesa's EGL/GL)" ON)
option(FACET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(FACET_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "The TrueType font for labels (Debian: fonts-dejavu-core)")

# ThreadSanitizer sees only what is instrumented: Debian's TBB is not, and TSan takes every
# handoff between its workers for a race. Build against a TBB built with TBB_SANITIZE=thread
# (scripts/tsan-tbb.sh) by pointing TBB_DIR at it.
option(FACET_TSAN "Build with ThreadSanitizer (needs an instrumented TBB: scripts/tsan-tbb.sh)" OFF)

option(FACET_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; the library instrumented)" OFF)

# The Python module (python/): on by default, off in the sanitizer builds, whose module the
# uninstrumented interpreter could not load.
if(FACET_SANITIZE OR FACET_TSAN OR FACET_FUZZ)
  set(facet_python_default OFF)
else()
  set(facet_python_default ON)
endif()
option(FACET_PYTHON "Build the Python module (pybind11, numpy) for Python3_EXECUTABLE" ${facet_python_default})
# Debian's interpreter, which python3-numpy and python3-pytest are installed for (another
# Python may come first on PATH).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")

if(FACET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FACET_FUZZ needs clang (CXX=clang++), for libFuzzer")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FACET_SANITIZE)
  # float-cast-overflow is not part of GCC's "undefined": a float out of an integer's range cast to it.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(FACET_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Freetype REQUIRED)
find_package(hwy REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)  # textures' and the tests' PNG decoder
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)  # textures' JPEG decoder
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
find_package(ZLIB REQUIRED)
find_package(OpenEXR REQUIRED)  # depth and normals as .exr
find_package(GIF REQUIRED)  # turntables as animated GIFs
pkg_check_modules(WEBPMUX REQUIRED IMPORTED_TARGET libwebpmux)  # and as animated WebPs

add_library(facet
  src/blend/a_buffer.cpp
  src/blend/blend_tile.cpp
  src/geometry/bounds.cpp
  src/geometry/closed_surface.cpp
  src/geometry/edges.cpp
  src/geometry/mesh_parts.cpp
  src/geometry/normals.cpp
  src/geometry/orientation.cpp
  src/geometry/sphere.cpp
  src/geometry/weld.cpp
  src/io/assimp_refusals.cpp
  src/io/atomic_file.cpp
  src/io/buffer_files.cpp
  src/io/declared_sizes.cpp
  src/io/gif_writer.cpp
  src/io/webp_writer.cpp
  src/io/gltf_counts.cpp
  src/io/import_assimp.cpp
  src/io/load_mesh.cpp
  src/io/mapped_file.cpp
  src/io/obj_guard.cpp
  src/io/off_reader.cpp
  src/io/ply_reader.cpp
  src/io/deflate_join.cpp
  src/io/png_rows.cpp
  src/io/igzip_deflate.cpp
  src/io/png_writer.cpp
  src/io/svg_writer.cpp
  src/io/texture_files.cpp
  src/lines/chain.cpp
  src/lines/closed_backs.cpp
  src/lines/draw_lines.cpp
  src/lines/edge_cache.cpp
  src/lines/edge_order.cpp
  src/lines/intersections.cpp
  src/lines/line_items.cpp
  src/lines/line_judge.cpp
  src/lines/line_raster.cpp
  src/lines/owner_test.cpp
  src/lines/polyline_rows.cpp
  src/lines/runs.cpp
  src/lines/segment_coverage.cpp
  src/lines/triangle_views.cpp
  src/lines/visibility.cpp
  src/shadow/closed_casters.cpp
  src/shadow/occluders.cpp
  src/shadow/shadow_maps.cpp
  src/shadow/shadow_pass.cpp
  src/texture/make_texture.cpp
  src/memory/huge_pages.cpp
  src/overlay/materials_chart.cpp
  src/overlay/text.cpp
  src/pipeline/blend_pass.cpp
  src/pipeline/hidden_back_faces.cpp
  src/pipeline/passes.cpp
  src/pipeline/renderer.cpp
  src/pipeline/surface_buffers.cpp
  src/pipeline/surface_pass.cpp
  src/raster/clip.cpp
  src/raster/setup.cpp
  src/raster/span_lanes.cpp
  src/raster/vertex_lanes.cpp
  src/raster/surface_ids.cpp
  src/raster/multisample_raster.cpp
  src/raster/tile_raster.cpp
  src/raster/vertex_stage.cpp
  src/scene/camera.cpp
  src/scene/floor.cpp
  src/scene/light.cpp
  src/scene/material_library.cpp
  src/scene/names.cpp
  src/scene/render_modes.cpp
  src/scene/scene.cpp
  src/shade/light_fragments.cpp
  src/shade/lighting.cpp
)
# Position-independent, for the Python module to link it in; calls within the library still
# bound at link time (no interposition of its own functions), so that they inline as before.
set_target_properties(facet PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(facet PRIVATE -fno-semantic-interposition)
# The version header, made from project()'s VERSION: the one place the version is written.
configure_file(include/facet/version.hpp.in ${CMAKE_BINARY_DIR}/include/facet/version.hpp @ONLY)
target_include_directories(facet PUBLIC include ${CMAKE_BINARY_DIR}/include PRIVATE src)
# No errno from math functions: lrint, llrint and sqrt then compile to single instructions (the
# same results) instead of calls into libm, once per pixel channel and vertex.
target_compile_options(facet PRIVATE -Wall -Wextra -fno-math-errno)
target_compile_definitions(facet PRIVATE FACET_FONT_PATH="${FACET_FONT_PATH}")
# The SIMD lanes do the scalar code's arithmetic in its order, for the same bits; GCC would
# otherwise fuse their multiplies and adds on the targets that have FMA (AVX2, AVX-512).
set_source_files_properties(src/raster/span_lanes.cpp src/raster/vertex_lanes.cpp
                            src/shade/light_fragments.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(facet PUBLIC glm::glm PRIVATE assimp::assimp TBB::tbb embree hwy::hwy PkgConfig::DEFLATE PkgConfig::ISAL PkgConfig::SPNG PkgConfig::TURBOJPEG ZLIB::ZLIB OpenEXR::OpenEXR GIF::GIF PkgConfig::WEBPMUX Freetype::Freetype
                      nlohmann_json::nlohmann_json)

# The options of a render as named flags, and render jobs run from them: one definition for the
# CLI (render, batch) and the Python module.
add_library(facet_flags STATIC
  apps/facet/band_output.cpp
  apps/facet/blend_flags.cpp
  apps/facet/buffer_files.cpp
  apps/facet/command_render.cpp
  apps/facet/errors.cpp
  apps/facet/frame_writer.cpp
  apps/facet/json_job.cpp
  apps/facet/line_flags.cpp
  apps/facet/option_flags.cpp
  apps/facet/render_flags.cpp
  apps/facet/scene_flags.cpp
  apps/facet/sequence_output.cpp
  apps/facet/shadow_flags.cpp
  apps/facet/views.cpp
)
target_include_directories(facet_flags PUBLIC apps/facet)
target_compile_options(facet_flags PRIVATE -Wall -Wextra)
target_link_libraries(facet_flags PUBLIC facet CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(facet_flags PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(facet_cli
  apps/facet/main.cpp
  apps/facet/command_batch.cpp
  apps/facet/command_info.cpp
  apps/facet/command_materials.cpp
  apps/facet/huge_pages.cpp
  apps/facet/progress.cpp
)
set_target_properties(facet_cli PROPERTIES OUTPUT_NAME facet RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(facet_cli PRIVATE -Wall -Wextra)
target_link_libraries(facet_cli PRIVATE facet_flags nlohmann_json::nlohmann_json)

# The README's library example, compiled so that it stays true.
add_executable(render_sphere_example examples/render_sphere.cpp)
target_link_libraries(render_sphere_example PRIVATE facet)

include(GNUInstallDirs)
install(TARGETS facet_cli facet)
install(DIRECTORY include/facet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
install(FILES ${CMAKE_BINARY_DIR}/include/facet/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/facet)

if(FACET_BUILD_TESTS)
  enable_testing()
  # The one-way order of src/'s folders, and front ends on the public API only.
  add_test(NAME layers COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
  add_subdirectory(tests)
  add_subdirectory(bench)  # needs the tests' OpenGL reference
endif()
if(FACET_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FACET_PYTHON)
  add_subdirectory(python)  # after enable_testing: it adds the Python tests
endif()
