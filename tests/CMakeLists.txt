find_package(GTest REQUIRED)
find_package(pugixml REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
include(GoogleTest)

# Where the tests find the project's data and the Debian test models.
set(FACET_TEST_DEFINITIONS
  FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FACET_CLI="$<TARGET_FILE:facet_cli>"
  ASSIMP_MODELS="/usr/share/assimp/models")

add_library(gl_reference STATIC gl_reference/gl_reference.cpp gl_reference/reference_mesh.cpp)
target_include_directories(gl_reference PUBLIC gl_reference)
target_link_libraries(gl_reference PUBLIC facet PRIVATE OpenGL::EGL OpenGL::GL PkgConfig::GLU
                      assimp::assimp)

function(facet_test name)
  add_executable(${name} ${ARGN} simd_target.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE ${FACET_TEST_DEFINITIONS})
  target_link_libraries(${name} PRIVATE facet gl_reference GTest::gtest GTest::gtest_main TBB::tbb
                        hwy::hwy)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${FACET_TEST_PROPERTIES})
endfunction()

facet_test(lighting_test lighting_test.cpp)
facet_test(raster_test raster_test.cpp)
facet_test(blend_test blend_test.cpp)
facet_test(geometry_test geometry_test.cpp)
facet_test(ply_test ply_test.cpp)
target_link_libraries(ply_test PRIVATE assimp::assimp)
facet_test(scene_test scene_test.cpp)
facet_test(import_test import_test.cpp)
# Mesa's driver is unloaded at exit with a few allocations of its own still live, which
# LeakSanitizer reports without a stack; leaks in facet are caught by every other test binary.
if(FACET_SANITIZE)
  set(FACET_TEST_PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
facet_test(parity_test parity_test.cpp)
facet_test(blend_parity_test blend_parity_test.cpp)
facet_test(line_parity_test line_parity_test.cpp)
facet_test(texture_test texture_test.cpp)
target_link_libraries(texture_test PRIVATE PkgConfig::SPNG ZLIB::ZLIB)
set(FACET_TEST_PROPERTIES)
facet_test(determinism_test determinism_test.cpp)
facet_test(renderer_test renderer_test.cpp)
facet_test(multisample_test multisample_test.cpp)
facet_test(allocation_test allocation_test.cpp)
facet_test(bands_test bands_test.cpp)
facet_test(shadow_test shadow_test.cpp)
facet_test(shadow_image_test shadow_image_test.cpp)
target_link_libraries(shadow_test PRIVATE embree)
facet_test(truth_test truth_test.cpp)
facet_test(modes_test modes_test.cpp)
facet_test(lines_test lines_test.cpp)
target_link_libraries(lines_test PRIVATE PkgConfig::SPNG pugixml::pugixml)
add_dependencies(lines_test facet_cli)
facet_test(png_test png_test.cpp)
target_link_libraries(png_test PRIVATE PkgConfig::SPNG PkgConfig::DEFLATE ZLIB::ZLIB TBB::tbb)
facet_test(hidden_back_faces_test hidden_back_faces_test.cpp)
facet_test(deflate_join_test deflate_join_test.cpp)
target_link_libraries(deflate_join_test PRIVATE PkgConfig::DEFLATE ZLIB::ZLIB)
facet_test(bad_input_test bad_input_test.cpp)
add_dependencies(bad_input_test facet_cli)
facet_test(cli_test cli_test.cpp)
add_dependencies(cli_test facet_cli)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json PkgConfig::SPNG OpenEXR::OpenEXR)

# The tests of what SIMD computes, again with each instruction set the dispatch can pick forced
# (tests/simd_target.cpp): pixels must not depend on which one this machine has. Once, in the
# plain build (the sanitizers check memory, not arithmetic; this is already the slowest part).
if(NOT FACET_SANITIZE AND NOT FACET_TSAN)
  foreach(target AVX3 AVX2 SSE4 SSSE3 SCALAR)
    foreach(binary parity_test blend_parity_test line_parity_test lines_test raster_test
                   bands_test determinism_test)
      add_test(NAME simd_${target}.${binary} COMMAND ${binary})
      set_tests_properties(simd_${target}.${binary} PROPERTIES
                           ENVIRONMENT FACET_TEST_SIMD_TARGET=${target} SKIP_RETURN_CODE 77
                           TIMEOUT 600)
    endforeach()
  endforeach()
endif()
