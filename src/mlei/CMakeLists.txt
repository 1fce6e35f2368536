# One folder per layer; each adds its sources to the library that owns it.
foreach(layer core stats gp prior acquisition search selection bo qd io tasks session experiments)
  add_subdirectory(${layer})
endforeach()
