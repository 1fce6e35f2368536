# qd layer: MAP-Elites; sources are added to mlei_qd.
