target_sources(mlei PRIVATE kernel.cpp grid_cross_covariance.cpp gaussian_process.cpp marginal_likelihood.cpp fit.cpp)
