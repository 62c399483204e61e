# Google Benchmark microbenchmarks are added here.
