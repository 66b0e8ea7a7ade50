namespace tessera::app {}
