"""planc's asv suite (airspeed velocity, as numpy, scipy and astropy keep theirs):
`time_` and `peakmem_` benchmarks with `params`, run by `asv run --python=same` on the
installed planc.  The scripts beside this folder are one-off experiments with records."""
