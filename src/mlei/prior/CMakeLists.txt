# prior layer: sources are added to the mlei library.
