# The Python module, for Debian's /usr/bin/python3 (the machines have another Python on PATH,
# without numpy): build/python/facet/, importable with PYTHONPATH=build/python.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 REQUIRED CONFIG)

pybind11_add_module(_facet
  src/module.cpp
  src/job_binding.cpp
  src/keywords.cpp
  src/mesh_binding.cpp
  src/render_binding.cpp
  src/scene_binding.cpp
)
target_link_libraries(_facet PRIVATE facet_flags)
target_compile_options(_facet PRIVATE -Wall -Wextra)
set(FACET_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/facet)
set_target_properties(_facet PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FACET_PYTHON_PACKAGE})
# The package's Python files beside the module, copied again whenever they change.
foreach(file __init__.py __init__.pyi distributed.py py.typed)
  configure_file(facet/${file} ${FACET_PYTHON_PACKAGE}/${file} COPYONLY)
endforeach()

# Installed where Debian's python3 looks for packages under the prefix (/usr/local by default).
set(FACET_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the facet package, under the prefix")
install(TARGETS _facet LIBRARY DESTINATION ${FACET_PYTHON_INSTALL_DIR}/facet)
install(FILES facet/__init__.py facet/__init__.pyi facet/distributed.py facet/py.typed
        DESTINATION ${FACET_PYTHON_INSTALL_DIR}/facet)

if(FACET_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                               ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FACET_CLI=$<TARGET_FILE:facet_cli>;FACET_DATA=${PROJECT_SOURCE_DIR}/data"
    TIMEOUT 600)
endif()
if(FACET_BUILD_TESTS)
  # cmake --install puts a package Debian's python imports (into a scratch prefix here).
  add_test(NAME python_install COMMAND bash -c
    "rm -rf \"$1\" && \"${CMAKE_COMMAND}\" --install \"$2\" --prefix \"$1\" >/dev/null && cd / && PYTHONPATH=\"$1/${FACET_PYTHON_INSTALL_DIR}\" \"$3\" -c 'import facet, os, sys; assert facet.__file__.startswith(os.environ[\"PYTHONPATH\"]), facet.__file__; assert facet.render(sys.argv[1], 32, 24).color.shape == (24, 32, 4)' \"$4\""
    _ ${CMAKE_BINARY_DIR}/python_install_test ${CMAKE_BINARY_DIR} ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/data/bunny.ply)
endif()
