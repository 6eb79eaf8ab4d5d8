# Benchmarks: facet against OpenGL on Mesa's llvmpipe, side by side in one process.
add_executable(compare_llvmpipe compare_llvmpipe.cpp)
target_compile_definitions(compare_llvmpipe PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ASSIMP_MODELS="/usr/share/assimp/models")
target_link_libraries(compare_llvmpipe PRIVATE facet gl_reference)

# Big smooth meshes for the line benchmarks (the bunny subdivided four times: 940k triangles).
add_executable(loop_subdivide loop_subdivide.cpp)
target_link_libraries(loop_subdivide PRIVATE facet)

# What shadows cost against the unshadowed frame (maps and exact), alternated in one process.
add_executable(shadow_cost shadow_cost.cpp)
target_compile_definitions(shadow_cost PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shadow_cost PRIVATE facet)

# What translucency costs against the same frame drawn opaque, alternated in one process.
add_executable(blend_cost blend_cost.cpp)
target_compile_definitions(blend_cost PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(blend_cost PRIVATE facet)

# What writing a frame as PNG costs, against the libspng + zlib encoder facet had before.
add_executable(png_cost png_cost.cpp)
target_compile_definitions(png_cost PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(png_cost PRIVATE facet PkgConfig::SPNG)

# Issue 14's million-triangle UV sphere as a PLY file, for the whole-command timing.
add_executable(uv_sphere uv_sphere.cpp)
target_link_libraries(uv_sphere PRIVATE glm::glm)
