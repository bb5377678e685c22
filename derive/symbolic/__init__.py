"""Build time, the SymPy toolkit: declarations, mechanics, characteristic (quasi-)polynomials,
stability criteria, delay approximations, discrete maps, D-subdivision, state space,
transfer functions. Knows no model and imports neither codegen nor the pipeline."""
