"""forcestab: symbolic derivation and code generation for the stability of
force-controlled machines with delayed and sampled feedback."""
