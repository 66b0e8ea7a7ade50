// placeholder until the FE model lands
