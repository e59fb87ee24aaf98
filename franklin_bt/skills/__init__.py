"""The skills the leaves call: perception, the map, the garage estimate, goals, planning,
control, the emergency stop's corridor, the navigator. They know nothing of py_trees or of
which robot runs them; they stand on franklin_bt.core only."""
