mlei_add_test(test_gp SOURCES test_kernel.cpp test_gaussian_process.cpp test_grid_cross_covariance.cpp test_fit.cpp LIBS mlei)
