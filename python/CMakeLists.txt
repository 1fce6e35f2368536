# The Python package `mlei`: the C++ extension mlei._mlei (bindings/) and the pure-Python modules
# over it (mlei/). In the build tree the package is assembled in <build>/python/mlei, so
#   PYTHONPATH=<build>/python python3 -c "import mlei"
# works without installing; `cmake --install` puts it under <prefix>/lib/pythonX.Y/site-packages.
set(MLEI_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/mlei)

set(binding_sources bindings/module.cpp bindings/convert.cpp bindings/bo.cpp bindings/gp.cpp
                    bindings/maps.cpp bindings/map_elites.cpp bindings/arm.cpp bindings/qd_benchmarks.cpp
                    bindings/test_functions.cpp bindings/stats.cpp)
if(MLEI_WITH_HEXAPOD)
  list(APPEND binding_sources bindings/hexapod.cpp)
endif()
# NO_EXTRAS: no LTO (the static libraries it links are not LTO objects) and no stripping.
pybind11_add_module(mlei_python MODULE NO_EXTRAS ${binding_sources})
set_target_properties(mlei_python PROPERTIES OUTPUT_NAME _mlei LIBRARY_OUTPUT_DIRECTORY ${MLEI_PYTHON_PACKAGE_DIR})
target_link_libraries(mlei_python PRIVATE mlei mlei_qd mlei_tasks mlei_experiments mlei_warnings)
target_include_directories(mlei_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bindings)
if(MLEI_WITH_HEXAPOD)
  target_link_libraries(mlei_python PRIVATE mlei_hexapod)
  target_compile_definitions(mlei_python PRIVATE MLEI_PYTHON_HEXAPOD=1)
endif()

# The pure-Python files, copied next to the extension whenever they change.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mlei/*.py ${CMAKE_CURRENT_SOURCE_DIR}/mlei/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/mlei/py.typed)
set(copied_files)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${MLEI_PYTHON_PACKAGE_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f}
                     ${MLEI_PYTHON_PACKAGE_DIR}/${name} DEPENDS ${f} VERBATIM)
  list(APPEND copied_files ${MLEI_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(mlei_python_files ALL DEPENDS ${copied_files})
add_dependencies(mlei_python mlei_python_files)

set(MLEI_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages/mlei
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS mlei_python LIBRARY DESTINATION ${MLEI_PYTHON_INSTALL_DIR})
install(FILES ${package_files} DESTINATION ${MLEI_PYTHON_INSTALL_DIR})
