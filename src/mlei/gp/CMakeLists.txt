target_sources(mlei PRIVATE kernel.cpp gaussian_process.cpp marginal_likelihood.cpp fit.cpp)
