# Benchmark executables of Global_conformal_parameterization go here.
