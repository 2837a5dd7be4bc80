"""File formats of the field (OpenSim .mot/.sto, ExternalLoads .xml, .trc, .c3d) and atomic output."""
