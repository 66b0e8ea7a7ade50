// placeholder until the molecular model lands
