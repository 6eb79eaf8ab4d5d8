# libFuzzer harnesses, one per format loadMesh reads by a path of its own, and one for the
# texture images (scripts/fuzz.sh runs them on the seed corpora of corpus/).
foreach(name ply off stl obj_mtl gltf texture)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE facet)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
